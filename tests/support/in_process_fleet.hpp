#pragma once
// A whole fleet in one process and one thread: the services' logic classes (physics, one boat
// node per boat, the shore station, the contact broadcaster), each on a participant of its own
// of one in-process bus (common/transport/memory/), all on one ManualClock. A test drives them
// round by round; the clock moves on (by `tick`) only after a round in which no sample was
// delivered, so every wait and timeout behaves as on a real fleet, in microseconds, and a run
// repeats exactly. For unit tests of the services' logic; the integration tests run processes.

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/core/clock.hpp"
#include "common/scenario/scenario.hpp"
#include "common/transport/memory/memory_bus.hpp"
#include "services/ais_broadcast/broadcaster.hpp"
#include "services/boat/boat_node.hpp"
#include "services/physics/physics_node.hpp"
#include "services/shore/shore_station.hpp"

namespace vfleet::test {

class InProcessFleet {
 public:
  struct Options {
    Clock::Duration tick = std::chrono::milliseconds(10);  // the clock's step when nothing moves
    bool push_missions = true;  // the shore pushes the scenario's missions at the start
    std::optional<double> duration_s;  // overrides the scenario's
    std::size_t contact_pages = ais_broadcast::Broadcaster::kMaxPages;  // the broadcaster's limit
    bool share_intent = true;  // false: no boat shares its intent, whatever the scenario says
  };

  // The scenario file's fleet, every service up, missions pushed. Throws std::invalid_argument
  // if the scenario does not load.
  explicit InProcessFleet(const std::string& scenario_path, Options options);
  explicit InProcessFleet(const std::string& scenario_path) : InProcessFleet(scenario_path, Options{}) {}
  // A scenario built by the test.
  InProcessFleet(scenario::Scenario scenario, Options options);
  ~InProcessFleet();

  // Spins every service once, without waiting; true if a sample was delivered meanwhile.
  bool Round();
  // Rounds until done() holds, advancing the clock when a round is idle; false if `limit` of
  // clock time passed first.
  bool RunUntil(const std::function<bool()>& done, Clock::Duration limit = std::chrono::minutes(10));
  // Until physics has finished the run.
  bool RunToEnd(Clock::Duration limit = std::chrono::minutes(10));

  // A participant of the test's own (a probe: readers of what the services publish).
  transport::Bus& Join(const std::string& name);
  // A participant the test owns: gone, with its writers' history, when the test drops it (a
  // one-shot process that exits).
  std::unique_ptr<transport::Bus> Connect(const std::string& name);
  // A process dies (kill -9): its node and its participant go away, and with them its writers'
  // transient-local history. `process` is physics, ais, shore or boat-ID. Start it again, as
  // the launcher would, with Restart: a new node from nothing.
  void Kill(const std::string& process);
  void Restart(const std::string& process);
  bool Running(const std::string& process) const;

  ManualClock& clock() noexcept { return clock_; }
  const scenario::Scenario& scenario() const noexcept { return scenario_; }
  physics::PhysicsNode& physics();
  boat::BoatNode& boat(const std::string& id);
  shore::ShoreStation& shore();
  bool has_broadcaster() const noexcept { return contacts_; }

 private:
  // A node with the participant it runs on (declared first: the bus outlives the node).
  template <typename Node>
  struct Service {
    std::unique_ptr<transport::Bus> bus;
    std::unique_ptr<Node> node;
  };

  void MakeBroadcaster();
  std::unique_ptr<Service<boat::BoatNode>> MakeBoat(const scenario::BoatConfig& config);
  void MakeShore();
  void MakePhysics();

  scenario::Scenario scenario_;
  Options options_;
  ManualClock clock_;
  transport::memory::MemoryDomain domain_;
  std::vector<std::unique_ptr<transport::Bus>> probes_;
  bool contacts_ = false;  // the scenario has a broadcaster
  std::unique_ptr<Service<ais_broadcast::Broadcaster>> broadcaster_;
  std::map<std::string, std::unique_ptr<Service<boat::BoatNode>>> boats_;
  std::unique_ptr<Service<shore::ShoreStation>> shore_;
  std::unique_ptr<Service<physics::PhysicsNode>> physics_;
};

// The scenario files of the service tests (tests/unit/services/scenarios/NAME).
std::string ServiceScenario(const std::string& name);

}  // namespace vfleet::test
