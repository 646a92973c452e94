#include "common/transport/cyclonedds/config.hpp"

#include <strings.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <tinyxml2.h>

namespace vfleet::transport::cyclonedds {
namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

// Cyclone matches element names and keywords regardless of case ("allowmulticast" is
// AllowMulticast), so the checks must too, or a differently spelled element would slip past.
bool SameWord(const char* a, const char* b) { return a != nullptr && b != nullptr && ::strcasecmp(a, b) == 0; }

std::vector<const XMLElement*> Children(const XMLElement* parent, const char* name) {
  std::vector<const XMLElement*> out;
  if (parent == nullptr) return out;
  for (const XMLElement* e = parent->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    if (SameWord(e->Name(), name)) out.push_back(e);
  }
  return out;
}

std::string Trimmed(const char* text) {
  std::string s = text != nullptr ? text : "";
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

std::string Where(const std::string& file, const XMLElement* e) {
  return file + ":" + std::to_string(e->GetLineNum());
}

// The attribute `name` of `e` regardless of case, as Cyclone reads it ("Address" is "address");
// nullptr if absent. `duplicate` is set when it is there under two spellings.
const char* AttributeOf(const XMLElement* e, const char* name, bool* duplicate = nullptr) {
  const char* found = nullptr;
  for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
    if (!SameWord(a->Name(), name)) continue;
    if (found != nullptr && duplicate != nullptr) *duplicate = true;
    found = a->Value();
  }
  return found;
}

// Collects the problems of one configuration text; each names the file and line.
class Inspector {
 public:
  Inspector(const std::string& where, ConfigFindings& findings) : where_(where), findings_(findings) {}

  void Inspect(const XMLElement* domain) {
    const XMLElement* general = Single(domain, "General");
    const XMLElement* discovery = Single(domain, "Discovery");
    CheckInterfaces(general, domain);
    CheckMulticast(general, domain);
    CheckTransport(general, domain);
    CheckDiscovery(discovery, domain);
    CheckDisabled(domain, "TCP");
    CheckDisabled(domain, "SharedMemory");
    findings_.summary = "UDPv4 on " + (interfaces_.empty() ? std::string("no interface") : interfaces_) +
                        ", multicast " + (multicast_.empty() ? std::string("unset") : multicast_) + ", peers " +
                        (peers_.empty() ? std::string("none") : peers_) + ", participant index " +
                        (index_.empty() ? std::string("unset") : index_);
  }

 private:
  void Problem(const XMLElement* at, const std::string& what) {
    findings_.problems.push_back({Where(where_, at), what});
  }

  // The one child `name` of `parent` (nullptr if absent); two are refused, since which of them
  // Cyclone applies is not something to rely on.
  const XMLElement* Single(const XMLElement* parent, const char* name) {
    const auto all = Children(parent, name);
    if (all.size() > 1) Problem(all[1], std::string("<") + name + "> appears more than once");
    return all.empty() ? nullptr : all.front();
  }

  // The text of a checked value element. It must be plain text: Cyclone joins the pieces around
  // a comment or CDATA section ("false<!-- -->,true" is "false,true"), which tinyxml2 does not.
  std::string Text(const XMLElement* e) {
    const tinyxml2::XMLNode* only = e->FirstChild();
    const tinyxml2::XMLText* text = only != nullptr ? only->ToText() : nullptr;
    if (only != nullptr && (only != e->LastChild() || text == nullptr || text->CData())) {
      Problem(e, std::string("<") + e->Name() + "> must hold plain text only (no comments, CDATA or elements)");
    }
    return Value(e, e->GetText());
  }

  // A checked attribute, spelled in any case.
  std::string Attr(const XMLElement* e, const char* name) {
    bool duplicate = false;
    const char* value = AttributeOf(e, name, &duplicate);
    if (duplicate) Problem(e, std::string("attribute ") + name + " appears more than once (in different case)");
    return Value(e, value);
  }

  // A reference to an environment variable cannot be verified here.
  std::string Value(const XMLElement* at, const char* text) {
    std::string value = Trimmed(text);
    if (value.find("${") != std::string::npos) {
      Problem(at, "'" + value + "' refers to an environment variable, which cannot be verified");
    }
    return value;
  }

  static bool IsLoopbackAddress(const std::string& address) {
    const std::string host = address.substr(0, address.rfind(':') == std::string::npos ? address.size()
                                                                                       : address.rfind(':'));
    return host == "127.0.0.1" || SameWord(host.c_str(), "localhost");
  }

  // Only `allowed` children inside `parent`: anything else there (a peer group, another kind of
  // interface) could add addresses the check does not read.
  void OnlyChildren(const XMLElement* parent, const char* allowed) {
    if (parent == nullptr) return;
    for (const XMLElement* e = parent->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
      if (!SameWord(e->Name(), allowed)) {
        Problem(e, "<" + std::string(e->Name()) + "> inside <" + parent->Name() + ">: only <" + allowed +
                       "> is verified there");
      }
    }
  }

  void CheckInterfaces(const XMLElement* general, const XMLElement* domain) {
    const XMLElement* interfaces = Single(general, "Interfaces");
    OnlyChildren(interfaces, "NetworkInterface");
    const auto listed = Children(interfaces, "NetworkInterface");
    if (listed.empty()) {
      Problem(interfaces != nullptr ? interfaces : (general != nullptr ? general : domain),
              "General/Interfaces must list NetworkInterface name=\"lo\": without it Cyclone picks the "
              "machine's external interface");
    }
    for (const XMLElement* nic : listed) {
      const std::string name = Attr(nic, "name");
      const std::string address = Attr(nic, "address");
      if (SameWord(Attr(nic, "autodetermine").c_str(), "true")) {
        Problem(nic, "NetworkInterface autodetermine=\"true\" lets Cyclone choose an external interface");
      } else if (!(name == "lo" && (address.empty() || address == "127.0.0.1")) &&
                 !(name.empty() && address == "127.0.0.1")) {
        Problem(nic, "NetworkInterface '" + (name.empty() ? address : name) + "' is not the loopback interface lo");
        interfaces_ += (interfaces_.empty() ? "" : ", ") + (name.empty() ? address : name);
      } else {
        interfaces_ += (interfaces_.empty() ? "" : ", ") + std::string("lo (127.0.0.1)");
      }
    }
    if (const XMLElement* old = Single(general, "NetworkInterfaceAddress")) {
      const std::string value = Text(old);
      if (value != "lo" && value != "127.0.0.1") Problem(old, "NetworkInterfaceAddress '" + value + "' is not lo");
    }
    if (const XMLElement* external = Single(general, "ExternalNetworkAddress")) {
      const std::string value = Text(external);
      if (value != "127.0.0.1" && !SameWord(value.c_str(), "auto")) {
        Problem(external, "ExternalNetworkAddress '" + value + "' advertises a non-loopback address");
      }
    }
  }

  void CheckMulticast(const XMLElement* general, const XMLElement* domain) {
    const XMLElement* allow = Single(general, "AllowMulticast");
    if (allow == nullptr) {
      Problem(general != nullptr ? general : domain,
              "General/AllowMulticast must be false: Cyclone's default sends multicast discovery");
      return;
    }
    const std::string value = Text(allow);
    if (!SameWord(value.c_str(), "false")) {
      Problem(allow, "AllowMulticast is '" + value + "', not false");
    } else {
      multicast_ = "off";
    }
  }

  void CheckTransport(const XMLElement* general, const XMLElement* /*domain*/) {
    if (const XMLElement* transport = Single(general, "Transport")) {
      const std::string value = Text(transport);
      if (!SameWord(value.c_str(), "udp") && !SameWord(value.c_str(), "default")) {
        Problem(transport, "Transport '" + value + "' is not udp");
      }
    }
    if (const XMLElement* udp6 = Single(general, "UseIPv6")) {
      if (SameWord(Text(udp6).c_str(), "true")) Problem(udp6, "UseIPv6 is not loopback IPv4");
    }
  }

  void CheckDisabled(const XMLElement* domain, const char* section) {
    const XMLElement* element = Single(domain, section);
    const XMLElement* enable = Single(element, "Enable");
    if (enable != nullptr && !SameWord(Text(enable).c_str(), "false")) {
      Problem(enable, std::string(section) + "/Enable must be false (or absent): only UDP on lo is verified");
    }
  }

  void CheckDiscovery(const XMLElement* discovery, const XMLElement* domain) {
    const XMLElement* at = discovery != nullptr ? discovery : domain;
    const XMLElement* index = Single(discovery, "ParticipantIndex");
    if (index == nullptr) {
      Problem(at, "Discovery/ParticipantIndex must be auto: Cyclone's default (none) finds no peer without "
                  "multicast");
    } else {
      const std::string value = Text(index);
      if (SameWord(value.c_str(), "auto")) {
        index_ = "auto";
      } else if (!value.empty() && value.find_first_not_of("0123456789") == std::string::npos) {
        index_ = value;
        findings_.highest_participant_index = std::atoi(value.c_str());
      } else {
        Problem(index, "ParticipantIndex '" + value + "' is neither auto nor a number");
      }
    }
    if (index_ == "auto") {
      const XMLElement* max = Single(discovery, "MaxAutoParticipantIndex");
      int value = 0;
      const std::string text = max != nullptr ? Text(max) : std::string();
      if (max == nullptr || text.empty() || text.find_first_not_of("0123456789") != std::string::npos ||
          (value = std::atoi(text.c_str())) < kMinAutoParticipantIndex) {
        Problem(max != nullptr ? max : at,
                "Discovery/MaxAutoParticipantIndex must be at least " + std::to_string(kMinAutoParticipantIndex) +
                    " (Cyclone's default, 9, stops the 11th process on a host)");
      } else if (value > kMaxAutoParticipantIndex) {
        Problem(max, "Discovery/MaxAutoParticipantIndex must be at most " + std::to_string(kMaxAutoParticipantIndex) +
                         ": discovery would reach the next domain's ports, 250 on");
      } else {
        index_ += " (max " + std::to_string(value) + ")";
        findings_.highest_participant_index = value;
      }
    }
    const XMLElement* peer_list = Single(discovery, "Peers");
    OnlyChildren(peer_list, "Peer");
    const auto peers = Children(peer_list, "Peer");
    if (peers.empty()) Problem(at, "Discovery/Peers must list Peer address=\"127.0.0.1\"");
    for (const XMLElement* peer : peers) {
      const std::string address = Attr(peer, "address");
      if (!IsLoopbackAddress(address)) Problem(peer, "Peer '" + address + "' is not on 127.0.0.1");
      if (peers_.find(address) == std::string::npos) peers_ += (peers_.empty() ? "" : ", ") + address;
    }
    if (const XMLElement* spdp = Single(discovery, "SPDPMulticastAddress")) {
      Text(spdp);  // irrelevant with multicast off, but no ${...} either
    }
  }

  const std::string& where_;
  ConfigFindings& findings_;
  std::string interfaces_;
  std::string multicast_;
  std::string peers_;
  std::string index_;
};

// The <Domain> elements of a parsed configuration; LoadConfig has checked there is exactly one.
const XMLElement* DomainOf(const XMLDocument& document) {
  const auto domains = Children(document.RootElement(), "Domain");
  return domains.empty() ? nullptr : domains.front();
}

}  // namespace

std::string DefaultConfigPath() { return VFLEET_DEFAULT_DDS_PROFILE; }

std::string ResolveConfigPath(const BusOptions& options) {
  if (!options.profile_path.empty()) return options.profile_path;
  if (const char* from_env = std::getenv(kConfigEnvironmentVariable); from_env != nullptr && *from_env != '\0') {
    return from_env;
  }
  return DefaultConfigPath();
}

Result<LoadedConfig> LoadConfig(const std::string& requested, int domain_id) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(requested, ec)) {
    return Error{requested, "the Cyclone DDS configuration does not exist or is not a file (set "
                            "BusOptions::profile_path or $" + std::string(kConfigEnvironmentVariable) + ")"};
  }
  LoadedConfig loaded;
  loaded.path = fs::canonical(requested, ec).string();
  if (ec) loaded.path = requested;
  std::ifstream in(requested, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in.good() && !in.eof()) return Error{loaded.path, "cannot read the Cyclone DDS configuration"};
  loaded.text = text.str();

  if (loaded.text.rfind("\xEF\xBB\xBF", 0) == 0) {
    return Error{loaded.path + ":1", "starts with a UTF-8 byte-order mark, which Cyclone DDS does not read"};
  }
  XMLDocument document;
  if (document.Parse(loaded.text.c_str(), loaded.text.size()) != tinyxml2::XML_SUCCESS) {
    return Error{loaded.path + ":" + std::to_string(document.ErrorLineNum()),
                 std::string("not well-formed XML: ") + document.ErrorStr()};
  }
  const XMLElement* root = document.RootElement();
  if (root == nullptr) return Error{loaded.path, "no <CycloneDDS> element"};
  if (const XMLElement* second = root->NextSiblingElement()) {
    return Error{Where(loaded.path, second), "<" + std::string(second->Name()) +
                                                 "> after the root element: a configuration has one root"};
  }
  if (!SameWord(root->Name(), "CycloneDDS")) {
    return Error{Where(loaded.path, root), "the root element is <" + std::string(root->Name()) +
                                               ">, not <CycloneDDS>"};
  }
  for (const XMLElement* e = root->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    if (!SameWord(e->Name(), "Domain")) {
      return Error{Where(loaded.path, e), "<" + std::string(e->Name()) +
                                              "> directly in <CycloneDDS>: settings belong inside <Domain>"};
    }
  }
  const auto domains = Children(root, "Domain");
  if (domains.size() != 1) {
    return Error{Where(loaded.path, root), "needs exactly one <Domain>, not " + std::to_string(domains.size()) +
                                               ": which one applies must not depend on the domain id"};
  }
  if (const auto id_elements = Children(domains.front(), "Id"); !id_elements.empty()) {
    return Error{Where(loaded.path, id_elements.front()), "<Id> inside <Domain> (deprecated): use <Domain Id=\"any\">"};
  }
  bool duplicate_id = false;
  const std::string id = Trimmed(AttributeOf(domains.front(), "Id", &duplicate_id));
  if (duplicate_id) return Error{Where(loaded.path, domains.front()), "<Domain> has its Id attribute twice"};
  if (!id.empty() && !SameWord(id.c_str(), "any") && id != std::to_string(domain_id)) {
    return Error{Where(loaded.path, domains.front()),
                 "<Domain Id=\"" + id + "\"> does not apply to domain " + std::to_string(domain_id) +
                     ": Cyclone would run that domain on its defaults (use Id=\"any\")"};
  }
  return loaded;
}

int HighestParticipantIndex(const std::string& text) { return InspectConfig(text, "").highest_participant_index; }

ConfigFindings InspectConfig(const std::string& text, const std::string& where) {
  ConfigFindings findings;
  XMLDocument document;
  const XMLElement* domain = nullptr;
  if (document.Parse(text.c_str(), text.size()) == tinyxml2::XML_SUCCESS) domain = DomainOf(document);
  if (domain == nullptr) {
    findings.problems.push_back({where, "no <Domain> to inspect"});
    return findings;
  }
  Inspector(where, findings).Inspect(domain);
  return findings;
}

Result<std::string> VerifyConfig(const LoadedConfig& config, bool allow_lan) {
  ConfigFindings findings = InspectConfig(config.text, config.path);
  const std::string head = "Cyclone DDS configuration (" + config.path + "): ";
  if (findings.problems.empty()) return head + findings.summary + " [verified]";
  if (!allow_lan) {
    findings.problems.insert(findings.problems.begin(),
                             Error{config.path, "the Cyclone DDS configuration is not loopback-only and the bus "
                                                "was not asked for a LAN profile (BusOptions::allow_lan); "
                                                "refusing to start"});
    return findings.problems;
  }
  std::string why;
  for (const auto& problem : findings.problems) why += (why.empty() ? "" : "; ") + problem.message;
  return head + findings.summary + " [LAN allowed: " + why + "]";
}

}  // namespace vfleet::transport::cyclonedds
