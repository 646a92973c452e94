#include "common/transport/fastdds/profile.hpp"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <system_error>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <tinyxml2.h>

#ifndef VFLEET_DEFAULT_DDS_PROFILE
#error "VFLEET_DEFAULT_DDS_PROFILE must be defined (common/transport/CMakeLists.txt)"
#endif

namespace vfleet::transport::fastdds {
namespace {

namespace dds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

// What the bus needs to know about a file before Fast DDS loads it.
struct FileSummary {
  std::string participant_profile;
  std::vector<std::string> transport_ids;
};

bool IsTrue(const char* attribute) { return attribute != nullptr && std::strcmp(attribute, "true") == 0; }

// Reads the file with the same XML parser Fast DDS uses, for two things Fast DDS does not offer:
// a syntax error with its line number, and the names the file defines.
Result<FileSummary> Summarize(const std::string& path) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
    return Error{path, std::string("not a well-formed XML file: ") + doc.ErrorStr()};
  }
  const tinyxml2::XMLElement* profiles = doc.RootElement();
  if (profiles != nullptr && std::strcmp(profiles->Name(), "dds") == 0) {
    profiles = profiles->FirstChildElement("profiles");
  }
  if (profiles == nullptr || std::strcmp(profiles->Name(), "profiles") != 0) {
    return Error{path,
                 "no <profiles> element (a Fast DDS profile file is <dds><profiles>...</profiles></dds>)"};
  }

  FileSummary summary;
  std::vector<std::string> names;
  std::vector<std::string> defaults;
  for (auto* p = profiles->FirstChildElement("participant"); p != nullptr;
       p = p->NextSiblingElement("participant")) {
    const char* name = p->Attribute("profile_name");
    if (name == nullptr || *name == '\0') return Error{path, "a <participant> profile has no profile_name"};
    names.emplace_back(name);
    if (IsTrue(p->Attribute("is_default_profile"))) defaults.emplace_back(name);
  }
  if (names.size() == 1) {
    summary.participant_profile = names.front();
  } else if (defaults.size() == 1) {
    summary.participant_profile = defaults.front();
  } else {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "'" : ", '") + n + "'";
    return Error{path, names.empty() ? std::string("no <participant> profile")
                                     : std::to_string(names.size()) + " participant profiles (" + list +
                                           ") and not exactly one marked is_default_profile=\"true\": "
                                           "the bus cannot tell which one to use"};
  }

  if (const auto* descriptors = profiles->FirstChildElement("transport_descriptors")) {
    for (auto* d = descriptors->FirstChildElement("transport_descriptor"); d != nullptr;
         d = d->NextSiblingElement("transport_descriptor")) {
      const auto* id = d->FirstChildElement("transport_id");
      if (id != nullptr && id->GetText() != nullptr) summary.transport_ids.emplace_back(id->GetText());
    }
  }
  return summary;
}

// Which file of this process defined each participant profile and transport id, so that a clash
// between files is reported instead of resolved silently by Fast DDS.
struct Registry {
  std::mutex mutex;
  std::map<std::string, std::string> profile_files;    // profile name -> canonical path
  std::map<std::string, std::string> transport_files;  // transport id -> canonical path
};

Registry& TheRegistry() {
  static Registry registry;
  return registry;
}

// True if Fast DDS loaded `path` on its own, through $FASTRTPS_DEFAULT_PROFILES_FILE.
bool IsFastDdsDefaultFile(const std::string& path) {
  const char* env = std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE");
  if (env == nullptr || *env == '\0') return false;
  std::error_code ec;
  const auto canonical = std::filesystem::canonical(env, ec);
  return !ec && canonical.string() == path;
}

// Refuses names that exist in Fast DDS's tables but were not loaded from `path` by this code (for
// instance from $FASTRTPS_DEFAULT_PROFILES_FILE or ./DEFAULT_FASTRTPS_PROFILES.xml).
Errors Clashes(const FileSummary& summary, const std::string& path, Registry& registry) {
  Errors errors;
  if (IsFastDdsDefaultFile(path)) return errors;  // the same file: its names are its own
  auto clash = [&](const char* what, const std::string& name,
                   const std::map<std::string, std::string>& owners, bool defined_in_fastdds) {
    const auto owner = owners.find(name);
    if (owner != owners.end() && owner->second == path) return;
    if (owner == owners.end() && !defined_in_fastdds) return;
    const std::string where = owner != owners.end() ? "by " + owner->second
                                                    : std::string(
                                                          "by a file Fast DDS loaded on its own "
                                                          "($FASTRTPS_DEFAULT_PROFILES_FILE or "
                                                          "./DEFAULT_FASTRTPS_PROFILES.xml)");
    errors.push_back({path, std::string(what) + " '" + name + "' is already defined in this process " +
                                where +
                                "; Fast DDS would keep that definition, so give each file its own names"});
  };
  dds::DomainParticipantQos probe;
  const bool profile_known = dds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(
                                 summary.participant_profile, probe) == ReturnCode::RETCODE_OK;
  clash("participant profile", summary.participant_profile, registry.profile_files, profile_known);
  for (const auto& id : summary.transport_ids) {
    const bool id_known = eprosima::fastrtps::xmlparser::XMLProfileManager::getTransportById(id) != nullptr;
    clash("transport_id", id, registry.transport_files, id_known);
  }
  return errors;
}

}  // namespace

std::string DefaultProfilePath() { return VFLEET_DEFAULT_DDS_PROFILE; }

std::string ResolveProfilePath(const BusOptions& options) {
  if (!options.profile_path.empty()) return options.profile_path;
  if (const char* from_env = std::getenv(kProfileEnvironmentVariable);
      from_env != nullptr && *from_env != '\0') {
    return from_env;
  }
  return DefaultProfilePath();
}

Result<LoadedProfile> LoadProfile(const std::string& requested) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(requested, ec)) {
    return Error{requested,
                 "the DDS profile does not exist or is not a file (set BusOptions::profile_path or $" +
                     std::string(kProfileEnvironmentVariable) + ")"};
  }
  const std::string path = fs::canonical(requested, ec).string();
  if (ec) return Error{requested, "cannot resolve the DDS profile's path: " + ec.message()};

  auto summary = Summarize(path);
  if (!summary) return summary.errors();

  auto* factory = dds::DomainParticipantFactory::get_instance();
  Registry& registry = TheRegistry();
  std::lock_guard<std::mutex> lock(registry.mutex);
  // Let Fast DDS read its own default files now, so that a name they define shows up as a clash
  // below instead of being loaded later and going unnoticed.
  if (factory->load_profiles() != ReturnCode::RETCODE_OK) {
    return Error{path, "Fast DDS failed to load its default profile files"};
  }
  const auto owner = registry.profile_files.find(summary->participant_profile);
  const bool already_loaded = owner != registry.profile_files.end() && owner->second == path;
  if (!already_loaded) {
    if (Errors clashes = Clashes(*summary, path, registry); !clashes.empty()) return clashes;
    const bool loaded = factory->load_XML_profiles_file(path) == ReturnCode::RETCODE_OK;
    // Fast DDS may keep the transports of a file it then failed on; they are this file's.
    for (const auto& id : summary->transport_ids) registry.transport_files[id] = path;
    if (!loaded) return Error{path, "Fast DDS could not load the profile file (its log above says why)"};
    registry.profile_files[summary->participant_profile] = path;
  }

  LoadedProfile loaded{path, summary->participant_profile, {}};
  if (factory->get_participant_qos_from_profile(loaded.profile_name, loaded.qos) != ReturnCode::RETCODE_OK) {
    return Error{path, "Fast DDS rejected participant profile '" + loaded.profile_name +
                           "' (its log above says why: e.g. an unknown element, a bad value or an undefined "
                           "transport_id)"};
  }
  return loaded;
}

}  // namespace vfleet::transport::fastdds
