#include "tests/support/in_process_fleet.hpp"

#include <stdexcept>

namespace vfleet::test {

InProcessFleet::InProcessFleet(const std::string& scenario_path, Options options) : options_(options) {
  Result<scenario::Scenario> loaded = scenario::LoadScenario(scenario_path);
  if (!loaded) throw std::invalid_argument(ToString(loaded.errors()));
  scenario_ = std::move(loaded).value();

  const bool contacts = !scenario_.obstacles.empty() || !scenario_.ais.files.empty();
  if (contacts) {
    broadcaster_ = std::make_unique<Service<ais_broadcast::Broadcaster>>();
    broadcaster_->bus = domain_.Join("ais");
    broadcaster_->node = std::make_unique<ais_broadcast::Broadcaster>(scenario_, *broadcaster_->bus, "ais", clock_);
    std::string error;
    if (!broadcaster_->node->Open(error)) throw std::invalid_argument(error);
  }
  for (const auto& b : scenario_.boats) boats_[b.id] = MakeBoat(b);
  shore_ = std::make_unique<Service<shore::ShoreStation>>();
  shore_->bus = domain_.Join("shore");
  shore_->node = std::make_unique<shore::ShoreStation>(*shore_->bus, clock_);
  if (options_.push_missions) {
    std::vector<msgs::Mission> missions;
    for (const auto& b : scenario_.boats) {
      if (b.mission) missions.push_back(msgs::Mission{b.id, 0, *b.mission});
    }
    shore_->node->Push(missions);
  }
  physics::PhysicsOptions po;
  po.expect_contacts = contacts;
  po.expect_readers = static_cast<int>(scenario_.boats.size()) + (contacts ? 1 : 0);
  po.duration_s = options_.duration_s;
  physics_ = std::make_unique<Service<physics::PhysicsNode>>();
  physics_->bus = domain_.Join("physics");
  physics_->node = std::make_unique<physics::PhysicsNode>(scenario_, po, *physics_->bus, clock_);
}

InProcessFleet::~InProcessFleet() = default;

std::unique_ptr<InProcessFleet::Service<boat::BoatNode>> InProcessFleet::MakeBoat(const scenario::BoatConfig& config) {
  auto s = std::make_unique<Service<boat::BoatNode>>();
  s->bus = domain_.Join("boat-" + config.id);
  boat::BoatConfig bc;
  bc.id = config.id;
  bc.kind = config.kind;
  s->node = std::make_unique<boat::BoatNode>(bc, *s->bus, clock_);
  return s;
}

bool InProcessFleet::Round() {
  const std::uint64_t before = domain_.deliveries();
  const auto none = std::chrono::nanoseconds(0);
  if (broadcaster_) broadcaster_->node->Spin(none);
  for (auto& [id, b] : boats_) {
    if (b) b->node->Spin(none);
  }
  shore_->node->Spin(std::chrono::milliseconds(0), nullptr);
  physics_->node->Spin(none);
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
  return RunUntil([this] { return physics_->node->finished(); }, limit);
}

transport::Bus& InProcessFleet::Join(const std::string& name) {
  probes_.push_back(domain_.Join(name));
  return *probes_.back();
}

boat::BoatNode& InProcessFleet::boat(const std::string& id) {
  auto it = boats_.find(id);
  if (it == boats_.end() || !it->second) throw std::invalid_argument("no running boat '" + id + "'");
  return *it->second->node;
}

void InProcessFleet::Kill(const std::string& boat_id) {
  auto it = boats_.find(boat_id);
  if (it == boats_.end()) throw std::invalid_argument("no boat '" + boat_id + "'");
  it->second.reset();
}

void InProcessFleet::Restart(const std::string& boat_id) {
  const scenario::BoatConfig* config = scenario_.FindBoat(boat_id);
  if (!config) throw std::invalid_argument("no boat '" + boat_id + "'");
  boats_[boat_id] = MakeBoat(*config);
}

std::string ServiceScenario(const std::string& name) { return std::string(VFLEET_SERVICE_SCENARIOS) + "/" + name; }

}  // namespace vfleet::test
