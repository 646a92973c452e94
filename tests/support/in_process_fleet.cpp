#include "tests/support/in_process_fleet.hpp"

#include <stdexcept>

namespace vfleet::test {

namespace {

scenario::Scenario Loaded(const std::string& path) {
  Result<scenario::Scenario> loaded = scenario::LoadScenario(path);
  if (!loaded) throw std::invalid_argument(ToString(loaded.errors()));
  return std::move(loaded).value();
}

}  // namespace

InProcessFleet::InProcessFleet(const std::string& scenario_path, Options options)
    : InProcessFleet(Loaded(scenario_path), options) {}

InProcessFleet::InProcessFleet(scenario::Scenario scenario, Options options)
    : scenario_(std::move(scenario)), options_(options) {
  contacts_ = !scenario_.obstacles.empty() || !scenario_.ais.files.empty();
  if (contacts_) MakeBroadcaster();
  for (const auto& b : scenario_.boats) boats_[b.id] = MakeBoat(b);
  MakeShore();
  if (options_.push_missions) {
    std::vector<msgs::Mission> missions;
    for (const auto& b : scenario_.boats) {
      if (b.mission) missions.push_back(msgs::Mission{b.id, 0, *b.mission, {}});
    }
    shore_->node->Push(missions);
  }
  MakePhysics();
}

InProcessFleet::~InProcessFleet() = default;

void InProcessFleet::MakeBroadcaster() {
  broadcaster_ = std::make_unique<Service<ais_broadcast::Broadcaster>>();
  broadcaster_->bus = domain_.Join("ais");
  broadcaster_->node = std::make_unique<ais_broadcast::Broadcaster>(scenario_, *broadcaster_->bus, "ais", clock_);
  std::string error;
  if (!broadcaster_->node->Open(error)) throw std::invalid_argument(error);
  broadcaster_->node->LimitPages(options_.contact_pages);
}

std::unique_ptr<InProcessFleet::Service<boat::BoatNode>> InProcessFleet::MakeBoat(const scenario::BoatConfig& config) {
  auto s = std::make_unique<Service<boat::BoatNode>>();
  s->bus = domain_.Join("boat-" + config.id);
  boat::BoatConfig bc;
  bc.id = config.id;
  bc.kind = config.kind;
  bc.home = config.start;  // as the launcher passes it: a restarted boat's home is its start
  bc.share_intent = config.share_intent && options_.share_intent;
  if (contacts_) bc.contacts.range_m = scenario_.ais.range_m;  // as the launcher passes it
  s->node = std::make_unique<boat::BoatNode>(bc, *s->bus, clock_);
  return s;
}

void InProcessFleet::MakeShore() {
  shore_ = std::make_unique<Service<shore::ShoreStation>>();
  shore_->bus = domain_.Join("shore");
  shore_->node = std::make_unique<shore::ShoreStation>(*shore_->bus, clock_, scenario_.BoatIds());
  shore_->node->KeepOthersMissions();  // as `vfleet-shore run` does
}

void InProcessFleet::MakePhysics() {
  physics::PhysicsOptions po;
  po.expect_contacts = contacts_;
  po.expect_readers = static_cast<int>(scenario_.boats.size()) + (contacts_ ? 1 : 0);
  po.duration_s = options_.duration_s;
  physics_ = std::make_unique<Service<physics::PhysicsNode>>();
  physics_->bus = domain_.Join("physics");
  physics_->node = std::make_unique<physics::PhysicsNode>(scenario_, po, *physics_->bus, clock_);
}

bool InProcessFleet::Round() {
  const std::uint64_t before = domain_.deliveries();
  const auto none = std::chrono::nanoseconds(0);
  if (broadcaster_) broadcaster_->node->Spin(none);
  for (auto& [id, b] : boats_) {
    if (b) b->node->Spin(none);
  }
  if (shore_) shore_->node->Spin(std::chrono::milliseconds(0), nullptr);
  if (physics_) physics_->node->Spin(none);
  return domain_.deliveries() != before;
}

bool InProcessFleet::RunUntil(const std::function<bool()>& done, Clock::Duration limit) {
  const Clock::TimePoint until = clock_.Now() + limit;
  while (!done()) {
    if (Round()) continue;
    if (clock_.Now() >= until) return false;
    clock_.Advance(options_.tick);
  }
  return true;
}

bool InProcessFleet::RunToEnd(Clock::Duration limit) {
  return RunUntil([this] { return physics_ && physics_->node->finished(); }, limit);
}

transport::Bus& InProcessFleet::Join(const std::string& name) {
  probes_.push_back(domain_.Join(name));
  return *probes_.back();
}

std::unique_ptr<transport::Bus> InProcessFleet::Connect(const std::string& name) { return domain_.Join(name); }

boat::BoatNode& InProcessFleet::boat(const std::string& id) {
  auto it = boats_.find(id);
  if (it == boats_.end() || !it->second) throw std::invalid_argument("no running boat '" + id + "'");
  return *it->second->node;
}

physics::PhysicsNode& InProcessFleet::physics() {
  if (!physics_) throw std::invalid_argument("physics is not running");
  return *physics_->node;
}

shore::ShoreStation& InProcessFleet::shore() {
  if (!shore_) throw std::invalid_argument("the shore station is not running");
  return *shore_->node;
}

bool InProcessFleet::Running(const std::string& process) const {
  if (process == "physics") return physics_ != nullptr;
  if (process == "shore") return shore_ != nullptr;
  if (process == "ais") return broadcaster_ != nullptr;
  auto it = process.rfind("boat-", 0) == 0 ? boats_.find(process.substr(5)) : boats_.end();
  return it != boats_.end() && it->second != nullptr;
}

void InProcessFleet::Kill(const std::string& process) {
  if (process == "physics") {
    physics_.reset();
  } else if (process == "shore") {
    shore_.reset();
  } else if (process == "ais") {
    broadcaster_.reset();
  } else if (auto it = process.rfind("boat-", 0) == 0 ? boats_.find(process.substr(5)) : boats_.end(); it != boats_.end()) {
    it->second.reset();
  } else {
    throw std::invalid_argument("no process '" + process + "' (physics, ais, shore, boat-ID)");
  }
}

void InProcessFleet::Restart(const std::string& process) {
  if (process == "physics") {
    MakePhysics();
  } else if (process == "shore") {
    MakeShore();
    // As `vfleet-shore run` starts: it takes back what the boats run, pushes the rest.
    for (int i = 0; i < 3; ++i) Round();
    std::vector<msgs::Mission> missions;
    for (const auto& b : scenario_.boats) {
      if (b.mission) missions.push_back(msgs::Mission{b.id, 0, *b.mission, {}});
    }
    shore_->node->Adopt(missions, nullptr);
  } else if (process == "ais") {
    if (contacts_) MakeBroadcaster();
  } else if (const scenario::BoatConfig* config =
                 process.rfind("boat-", 0) == 0 ? scenario_.FindBoat(process.substr(5)) : nullptr) {
    boats_[config->id] = MakeBoat(*config);
  } else {
    throw std::invalid_argument("no process '" + process + "' (physics, ais, shore, boat-ID)");
  }
}

std::string ServiceScenario(const std::string& name) { return std::string(VFLEET_SERVICE_SCENARIOS) + "/" + name; }

}  // namespace vfleet::test
