#include "services/keys/documents.hpp"


namespace vfleet::keys {
namespace {

// Every domain a secure fleet may run on (security::kMaxSecureDomain; plain ones go to 232).
const std::string kDomains = "<domains><id_range><min>0</min><max>" + std::to_string(security::kMaxSecureDomain) +
                             "</max></id_range></domains>";

std::string Topics(const std::vector<std::string>& topics) {
  std::string out = "<topics>";
  for (const auto& t : topics) out += "<topic>" + t + "</topic>";
  return out + "</topics>";
}

// A <publish> or <subscribe> rule of the default partition; none for no topics (Fast DDS refuses a
// rule without a topic: the observer publishes nothing).
std::string Rule(const char* what, const std::vector<std::string>& topics) {
  if (topics.empty()) return {};
  return std::string("        <") + what + ">" + Topics(topics) + "</" + what + ">\n";
}

// One <publish> or <subscribe> rule per partitioned topic.
std::string PartitionRules(const char* what, const std::vector<security::PartitionedTopic>& topics) {
  std::string out;
  for (const auto& t : topics) {
    out += std::string("        <") + what + "><topics><topic>" + t.topic + "</topic></topics><partitions><partition>" +
           t.partition + "</partition></partitions></" + what + ">\n";
  }
  return out;
}

}  // namespace

std::string GovernanceXml() {
  return std::string(
             "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
             "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
             "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/"
             "omg_shared_ca_governance.xsd\">\n"
             "  <domain_access_rules>\n"
             "    <domain_rule>\n      ") +
         kDomains +
         "\n"
         "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
         "      <enable_join_access_control>true</enable_join_access_control>\n"
         "      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
         "      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
         "      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>\n"
         "      <topic_access_rules>\n"
         "        <topic_rule>\n"
         "          <topic_expression>*</topic_expression>\n"
         "          <enable_discovery_protection>true</enable_discovery_protection>\n"
         "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
         "          <enable_read_access_control>true</enable_read_access_control>\n"
         "          <enable_write_access_control>true</enable_write_access_control>\n"
         "          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>\n"
         "          <data_protection_kind>ENCRYPT</data_protection_kind>\n"
         "        </topic_rule>\n"
         "      </topic_access_rules>\n"
         "    </domain_rule>\n"
         "  </domain_access_rules>\n"
         "</dds>\n";
}

std::string PermissionsXml(const std::string& subject, const security::Grant& grant, const std::string& not_before,
                           const std::string& not_after) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/"
         "omg_shared_ca_permissions.xsd\">\n"
         "  <permissions>\n"
         "    <grant name=\"vfleet\">\n"
         "      <subject_name>" + subject + "</subject_name>\n"
         "      <validity><not_before>" + not_before + "</not_before><not_after>" + not_after +
         "</not_after></validity>\n"
         "      <allow_rule>\n        " + kDomains + "\n" +
         Rule("publish", grant.publish) + Rule("subscribe", grant.subscribe) +
         PartitionRules("publish", grant.publish_in) + PartitionRules("subscribe", grant.subscribe_in) +
         "      </allow_rule>\n"
         "      <default>DENY</default>\n"
         "    </grant>\n"
         "  </permissions>\n"
         "</dds>\n";
}

}  // namespace vfleet::keys
