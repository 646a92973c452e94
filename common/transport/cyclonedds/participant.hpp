#pragma once
// One Cyclone DDS participant with its topics and data notifier.
//
// Shared (std::shared_ptr) by the bus and by every writer and reader made from it, so that the
// participant is deleted after the last of them, whatever order a service destroys them in.
// Cyclone allows one domain (one configuration) per domain id and process; participants of a
// process on the same id share it (counted under one lock), and it is deleted with the last.

#include <dds/dds.h>

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>

#include "common/core/result.hpp"
#include "common/transport/bus.hpp"
#include "common/transport/cyclonedds/config.hpp"
#include "common/transport/data_notifier.hpp"

namespace vfleet::transport::cyclonedds {

// "Bad Parameter (-3)": Cyclone's text for a return code, for error messages.
std::string ReturnCodeName(dds_return_t code);

// The configuration a participant of `options` would be created from, and the description of
// its verified transport: the domain id, the configuration (config.hpp) and its ports checked,
// nothing created.
struct VerifiedConfig {
  LoadedConfig config;
  std::string description;
};
Result<VerifiedConfig> LoadVerifiedConfig(const BusOptions& options);

class Participant {
 public:
  // Loads the configuration (config.hpp), verifies it, creates (or joins) the domain from exactly
  // that text and the participant on options.domain_id.
  static Result<std::shared_ptr<Participant>> Create(const BusOptions& options);

  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  // The topic `name` with the type of `descriptor`, created on first use. Throws
  // std::runtime_error if Cyclone refuses, std::invalid_argument if `name` carries another type.
  dds_entity_t TopicFor(std::string_view name, const dds_topic_descriptor_t& descriptor);

  dds_entity_t entity() const { return participant_; }
  DataNotifier& notifier() { return notifier_; }
  const std::string& transport_description() const { return transport_description_; }
  // The keystore role this participant holds ("" when it is not secure).
  const std::string& security_role() const { return security_role_; }

 private:
  Participant() = default;

  int domain_id_ = -1;  // >= 0 once this participant holds its domain
  dds_entity_t participant_ = 0;
  std::mutex topics_mutex_;
  struct TopicEntry {
    dds_entity_t entity;
    std::string type_name;
  };
  std::map<std::string, TopicEntry, std::less<>> topics_;
  DataNotifier notifier_;
  std::string transport_description_;
  std::string security_role_;
};

}  // namespace vfleet::transport::cyclonedds
