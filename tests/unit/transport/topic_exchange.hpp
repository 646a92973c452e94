#pragma once
// Writers and readers for every topic of topics.hpp carrying the sample values of
// sample_messages.hpp: used on both sides of the two-process tests (the test and transport_peer).

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/transport/bus.hpp"

namespace vfleet::transport::test {

enum class Topics { kAll, kTransientLocal };

class SampleWriters {
 public:
  SampleWriters(Bus& bus, Topics which);
  // Waits (on the bus, so never a fixed sleep) until every writer has matched a reader.
  bool WaitMatched(Bus& bus, std::chrono::steady_clock::time_point deadline) const;
  int min_matched() const;
  // Writes each topic's sample once; the first failure's message, or empty.
  std::string WriteAll() const;

 private:
  std::vector<std::function<int()>> matched_;
  std::vector<std::function<std::string()>> write_;
};

class SampleReaders {
 public:
  SampleReaders(Bus& bus, Topics which);
  // Waits until every reader has matched a writer. Only then is a volatile sample written
  // afterwards sure to arrive: a writer that matched a reader first may send before the reader
  // knows the writer, and a volatile reader then drops it.
  bool WaitMatched(Bus& bus, std::chrono::steady_clock::time_point deadline) const;
  // Takes what arrived, waiting on the bus until every topic's sample came in or the deadline.
  bool WaitAll(Bus& bus, std::chrono::steady_clock::time_point deadline);
  // Topics whose sample has not arrived (or arrived different), e.g. "vf_mission (1 differed)".
  std::string missing() const;
  std::uint64_t rejected() const;

 private:
  struct Entry {
    std::string topic;
    std::function<void(int& equal, int& different)> take;
    std::function<std::uint64_t()> rejected;
    std::function<int()> matched;
    int equal = 0;
    int different = 0;
  };
  std::vector<Entry> entries_;
};

}  // namespace vfleet::transport::test
