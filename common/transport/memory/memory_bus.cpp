#include "common/transport/memory/memory_bus.hpp"

#include <algorithm>
#include <deque>
#include <map>
#include <mutex>
#include <stdexcept>
#include <typeindex>
#include <utility>
#include <vector>

#include "common/transport/data_notifier.hpp"
#include "common/transport/memory/instance_key.hpp"
#include "common/transport/wire_support/bounds.hpp"

namespace vfleet::transport::memory {

template <typename T>
class MemoryWriter;
template <typename T>
class MemoryReader;

// One topic's endpoints. Guarded by the domain's mutex.
template <typename T>
struct TopicState {
  Qos qos;
  std::vector<MemoryWriter<T>*> writers;  // in creation order
  std::vector<MemoryReader<T>*> readers;
};

class DomainState {
 public:
  std::mutex mutex;
  std::uint64_t deliveries = 0;  // guarded by mutex

  // The topic of that name, made on first use; the caller holds `mutex`.
  template <typename T>
  TopicState<T>& TopicFor(const Topic<T>& topic) {
    const std::string name(topic.name);
    auto it = topics_.find(name);
    if (it == topics_.end()) {
      auto state = std::make_shared<TopicState<T>>();
      state->qos = topic.qos;
      it = topics_.emplace(name, Entry{std::type_index(typeid(T)), std::move(state)}).first;
    } else if (it->second.type != std::type_index(typeid(T))) {
      throw std::invalid_argument("vfleet memory bus: topic '" + name + "' already carries another message type");
    }
    return *static_cast<TopicState<T>*>(it->second.state.get());
  }

 private:
  struct Entry {
    std::type_index type;
    std::shared_ptr<void> state;
  };
  std::map<std::string, Entry> topics_;
};

// As DDS matches partitions: the same name, or a reader in the wildcard and a writer in any named one.
inline bool PartitionsMatch(const std::string& reader, const std::string& writer) {
  return reader == writer || (reader == kAnyPartition && !writer.empty());
}

template <typename T>
class MemoryReader final : public Reader<T> {
 public:
  MemoryReader(std::shared_ptr<DomainState> domain, std::shared_ptr<DataNotifier> notifier, const Topic<T>& topic)
      : domain_(std::move(domain)), notifier_(std::move(notifier)), partition_(topic.partition) {
    std::lock_guard<std::mutex> lock(domain_->mutex);
    topic_ = &domain_->TopicFor(topic);
    topic_->readers.push_back(this);
    if (topic.qos.durability == Durability::kTransientLocal) {
      for (const MemoryWriter<T>* w : topic_->writers) {
        if (PartitionsMatch(partition_, w->partition())) w->Replay(*this);
      }
    }
  }
  ~MemoryReader() override {
    std::lock_guard<std::mutex> lock(domain_->mutex);
    auto& readers = topic_->readers;
    readers.erase(std::remove(readers.begin(), readers.end(), this), readers.end());
  }
  MemoryReader(const MemoryReader&) = delete;
  MemoryReader& operator=(const MemoryReader&) = delete;

  std::vector<T> Take() override {
    std::lock_guard<std::mutex> lock(domain_->mutex);
    std::vector<T> out(std::make_move_iterator(unread_.begin()), std::make_move_iterator(unread_.end()));
    unread_.clear();
    return out;
  }
  int matched_writers() const override {
    std::lock_guard<std::mutex> lock(domain_->mutex);
    return static_cast<int>(std::count_if(topic_->writers.begin(), topic_->writers.end(),
                                          [&](const MemoryWriter<T>* w) { return PartitionsMatch(partition_, w->partition()); }));
  }
  const std::string& partition() const noexcept { return partition_; }
  // A writer of this process is alive for as long as it exists: a killed service's go with it.
  int alive_writers() const override { return matched_writers(); }
  std::uint64_t rejected() const override {
    std::lock_guard<std::mutex> lock(domain_->mutex);
    return rejected_;
  }
  void SetWakes(bool wakes) override {
    bool unread = false;
    {
      std::lock_guard<std::mutex> lock(domain_->mutex);
      wakes_ = wakes;
      unread = !unread_.empty();
    }
    if (wakes && unread) notifier_->Notify();
  }

  // With the domain's mutex held.
  void Deliver(const T& value) {
    ++domain_->deliveries;
    if (unread_.size() >= kMaxUnreadSamples) {
      unread_.pop_front();
      ++rejected_;
    }
    unread_.push_back(value);
    if (wakes_ || unread_.size() >= Reader<T>::kWakeBatch) notifier_->Notify();
  }

 private:
  std::shared_ptr<DomainState> domain_;
  std::shared_ptr<DataNotifier> notifier_;
  std::string partition_;
  TopicState<T>* topic_ = nullptr;
  std::deque<T> unread_;
  bool wakes_ = true;  // under the domain's mutex
  std::uint64_t rejected_ = 0;
};

template <typename T>
class MemoryWriter final : public Writer<T> {
 public:
  MemoryWriter(std::shared_ptr<DomainState> domain, const Topic<T>& topic)
      : domain_(std::move(domain)), qos_(topic.qos), name_(topic.name), partition_(topic.partition) {
    std::lock_guard<std::mutex> lock(domain_->mutex);
    topic_ = &domain_->TopicFor(topic);
    topic_->writers.push_back(this);
  }
  ~MemoryWriter() override {
    std::lock_guard<std::mutex> lock(domain_->mutex);
    auto& writers = topic_->writers;
    writers.erase(std::remove(writers.begin(), writers.end(), this), writers.end());
  }
  MemoryWriter(const MemoryWriter&) = delete;
  MemoryWriter& operator=(const MemoryWriter&) = delete;

  Result<bool> Write(const T& value) override {
    Errors errors = WireBoundErrors(value);
    if (!errors.empty()) return errors;
    std::lock_guard<std::mutex> lock(domain_->mutex);
    for (MemoryReader<T>* r : topic_->readers) {
      if (PartitionsMatch(r->partition(), partition_)) r->Deliver(value);
    }
    if (qos_.durability == Durability::kTransientLocal) Keep(value);
    return true;
  }
  int matched_readers() const override {
    std::lock_guard<std::mutex> lock(domain_->mutex);
    return static_cast<int>(std::count_if(topic_->readers.begin(), topic_->readers.end(),
                                          [&](const MemoryReader<T>* r) { return PartitionsMatch(r->partition(), partition_); }));
  }
  const std::string& partition() const noexcept { return partition_; }
  bool WaitForAcknowledgments(std::chrono::nanoseconds /*timeout*/) override { return true; }

  // What a late transient-local reader gets; with the domain's mutex held.
  void Replay(MemoryReader<T>& reader) const {
    for (const auto& [key, value] : history_) reader.Deliver(value);
  }

 private:
  // Keep-last per instance: the oldest sample of the instance goes once it has more than depth.
  void Keep(const T& value) {
    const std::string& key = InstanceKey(value);
    history_.emplace_back(key, value);
    const auto same = [&](const std::pair<std::string, T>& kept) { return kept.first == key; };
    if (static_cast<int>(std::count_if(history_.begin(), history_.end(), same)) > std::max(1, qos_.history_depth)) {
      history_.erase(std::find_if(history_.begin(), history_.end(), same));
    }
  }

  std::shared_ptr<DomainState> domain_;
  Qos qos_;
  std::string name_;
  std::string partition_;
  TopicState<T>* topic_ = nullptr;
  std::deque<std::pair<std::string, T>> history_;
};

namespace {

#define VFLEET_MEMORY_ENDPOINTS(Message)                                                             \
  std::unique_ptr<Writer<msgs::Message>> CreateWriter(const Topic<msgs::Message>& topic) override { \
    return std::make_unique<MemoryWriter<msgs::Message>>(domain_, topic);                          \
  }                                                                                                 \
  std::unique_ptr<Reader<msgs::Message>> CreateReader(const Topic<msgs::Message>& topic) override { \
    return std::make_unique<MemoryReader<msgs::Message>>(domain_, notifier_, topic);               \
  }

class MemoryBus final : public Bus {
 public:
  MemoryBus(std::shared_ptr<DomainState> domain, std::string name)
      : domain_(std::move(domain)), notifier_(std::make_shared<DataNotifier>()), name_(std::move(name)) {}

  bool Wait(std::chrono::nanoseconds timeout) override { return notifier_->Wait(timeout); }
  bool WaitForSamples(std::size_t samples, std::chrono::nanoseconds timeout) override {
    return notifier_->Wait(timeout, samples);
  }
  std::string transport_description() const override { return "in-process memory bus (participant " + name_ + ")"; }

  VFLEET_FOR_EACH_TOPIC_MESSAGE(VFLEET_MEMORY_ENDPOINTS)

 private:
  std::shared_ptr<DomainState> domain_;
  std::shared_ptr<DataNotifier> notifier_;
  std::string name_;
};

#undef VFLEET_MEMORY_ENDPOINTS

}  // namespace

MemoryDomain::MemoryDomain() : state_(std::make_shared<DomainState>()) {}
MemoryDomain::~MemoryDomain() = default;

std::unique_ptr<Bus> MemoryDomain::Join(const std::string& participant_name) {
  return std::make_unique<MemoryBus>(state_, participant_name);
}

std::uint64_t MemoryDomain::deliveries() const {
  std::lock_guard<std::mutex> lock(state_->mutex);
  return state_->deliveries;
}

}  // namespace vfleet::transport::memory
