// Field-by-field agreement of "vfleet-ais decode" with gpsd's "gpsdecode -j", the outside
// reference, on every message both decode: the repository's sample (merged and split type 24 modes)
// and a generated corpus of random messages of every supported type. Exit 0 on agreement, 1 on
// any difference, 77 (skipped) without gpsdecode.
//
//   ais_gpsdecode_compare VFLEET_AIS_BINARY SAMPLE_DIR [WORK_DIR]
//
// The two outputs are aligned as sequences (both keep input order) on (type, mmsi, part), with
// the alignment that maximises the number of equal fields, so that a message one side rejects
// cannot shift the pairing. Every gpsd field except "device" must be present and equal.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ais_test_support.hpp"

namespace {

using Json = nlohmann::json;
namespace test = vfleet::ais::test;

const std::set<int> kSupported = {1, 2, 3, 5, 18, 19, 21, 24, 27};

std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

bool Run(const std::string& command, std::string& out) {
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return false;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  return ::pclose(pipe) == 0;
}

std::vector<Json> ParseLines(const std::string& text, bool gpsd) {
  std::vector<Json> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \r") == std::string::npos) continue;
    Json j = Json::parse(line);
    if (gpsd && (j.value("class", "") != "AIS" || !kSupported.count(j.value("type", 0)))) continue;
    out.push_back(std::move(j));
  }
  return out;
}

std::string KeyOf(const Json& j) {
  return std::to_string(j.value("type", 0)) + "/" + std::to_string(j.value("mmsi", 0U)) + "/" +
         j.value("part", std::string());
}

int EqualFields(const Json& gpsd, const Json& mine) {
  int equal = 0;
  for (const auto& item : gpsd.items()) {
    if (item.key() != "device" && mine.contains(item.key()) && mine[item.key()] == item.value()) ++equal;
  }
  return equal;
}

struct Report {
  std::size_t gpsd = 0, mine = 0, paired = 0, fields = 0, mismatches = 0;
  std::vector<std::string> only_gpsd, only_mine;
};

Report Compare(const std::string& name, const std::vector<Json>& g, const std::vector<Json>& m) {
  // Weighted longest common subsequence: pairs need equal keys; a pair scores its equal fields.
  const std::size_t n = g.size(), k = m.size();
  std::vector<std::string> gk(n), mk(k);
  for (std::size_t i = 0; i < n; ++i) gk[i] = KeyOf(g[i]);
  for (std::size_t j = 0; j < k; ++j) mk[j] = KeyOf(m[j]);
  const auto score = [&](std::size_t i, std::size_t j) { return 1000 + EqualFields(g[i], m[j]); };
  std::vector<std::vector<int>> best(n + 1, std::vector<int>(k + 1, 0));
  for (std::size_t i = n; i-- > 0;) {
    for (std::size_t j = k; j-- > 0;) {
      int v = std::max(best[i + 1][j], best[i][j + 1]);
      if (gk[i] == mk[j]) v = std::max(v, best[i + 1][j + 1] + score(i, j));
      best[i][j] = v;
    }
  }
  Report r;
  r.gpsd = n;
  r.mine = k;
  std::vector<bool> used_g(n), used_m(k);
  for (std::size_t i = 0, j = 0; i < n && j < k;) {
    if (gk[i] == mk[j] && best[i][j] == best[i + 1][j + 1] + score(i, j)) {
      used_g[i] = used_m[j] = true;
      ++r.paired;
      std::set<std::string> keys;
      for (const auto& item : g[i].items()) if (item.key() != "device") keys.insert(item.key());
      for (const auto& item : m[j].items()) keys.insert(item.key());
      for (const auto& key : keys) {
        ++r.fields;
        const bool in_g = g[i].contains(key), in_m = m[j].contains(key);
        if (in_g && in_m && g[i][key] == m[j][key]) continue;
        ++r.mismatches;
        std::cout << "  " << name << ": MISMATCH type " << g[i]["type"] << " mmsi " << g[i]["mmsi"] << " field "
                  << key << ": gpsd " << (in_g ? g[i][key].dump() : "(absent)") << ", vfleet "
                  << (in_m ? m[j][key].dump() : "(absent)") << '\n';
      }
      ++i;
      ++j;
    } else if (best[i + 1][j] >= best[i][j + 1]) {
      ++i;
    } else {
      ++j;
    }
  }
  for (std::size_t i = 0; i < n; ++i) if (!used_g[i]) r.only_gpsd.push_back(gk[i]);
  for (std::size_t j = 0; j < k; ++j) if (!used_m[j]) r.only_mine.push_back(mk[j]);
  std::cout << name << ": gpsd " << r.gpsd << " messages of the supported types, vfleet " << r.mine
            << "; compared " << r.paired << " messages, " << r.fields << " fields, " << r.mismatches
            << " mismatches\n";
  for (const auto& s : r.only_gpsd) std::cout << "    decoded by gpsd only: " << s << '\n';
  for (const auto& s : r.only_mine) std::cout << "    decoded by vfleet only: " << s << '\n';
  return r;
}

// Random messages of every supported type and valid length, "not available" codes sprinkled in,
// type 24 halves in pairs on the same or another channel. Fixed seed: the same corpus each run.
std::string RandomCorpus(std::size_t count) {
  std::mt19937_64 rng(0x5eed);
  const auto bits = [&](std::size_t n) {
    std::string s;
    for (std::size_t i = 0; i < n; ++i) s += (rng() & 1) ? '1' : '0';
    return s;
  };
  const auto pick = [&](std::initializer_list<int> v) { return *(v.begin() + rng() % v.size()); };
  std::string out;
  int sequence = 0;
  const auto emit = [&](const std::string& b, const std::string& channel) {
    if (b.size() > 336) {
      sequence = (sequence + 1) % 10;
      for (const auto& s : test::MultiSentence(b, sequence, channel)) out += s + "\n";
    } else {
      out += test::SingleSentence(b, channel) + "\n";
    }
  };
  for (std::size_t n = 0; n < count; ++n) {
    const int type = pick({1, 2, 3, 5, 18, 19, 21, 24, 27});
    const std::string channel = (rng() & 1) ? "A" : "B";
    int length = 168;
    switch (type) {
      case 1: length = pick({163, 168}); break;
      case 5: length = pick({420, 424}); break;
      case 19: length = 312; break;
      case 21: length = pick({272, 290, 308, 350, 360}); break;
      case 27: length = pick({96, 168}); break;
      default: break;
    }
    std::string b = test::BitWriter().U(static_cast<std::uint64_t>(type), 6).bits() +
                    bits(static_cast<std::size_t>(length - 6));
    if (type <= 3 && rng() % 3 == 0) b.replace(42, 8, test::BitWriter().S(pick({-128, -127, 127, 0, -11, 50}), 8).bits());
    if ((type <= 3 || type == 18 || type == 19) && rng() % 3 == 0) {
      b.replace(type <= 3 ? 50 : 46, 10, test::BitWriter().U(static_cast<std::uint64_t>(pick({1022, 1023, 0})), 10).bits());
    }
    if (type == 24) {
      const std::uint32_t mmsi = rng() % 2 ? static_cast<std::uint32_t>(rng() % (1U << 30))
                                           : 980000000U + static_cast<std::uint32_t>(rng() % 10000000);
      if (rng() % 4 != 0) emit(test::Type24ABits(mmsi, "NAME" + std::to_string(n)), rng() % 4 ? channel : "B");
      b = test::BitWriter().U(24, 6).U(rng() % 4, 2).U(mmsi, 30).U(1, 2).bits() + bits(128);
    }
    emit(b, channel);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: ais_gpsdecode_compare VFLEET_AIS_BINARY SAMPLE_DIR [WORK_DIR]\n";
    return 2;
  }
  const std::string binary = argv[1];
  const std::string sample = std::string(argv[2]) + "/real-sample.nmea";
  const std::string work = argc > 3 ? argv[3] : std::filesystem::temp_directory_path().string();
  std::string found;
  if (!Run("command -v gpsdecode", found) || found.empty()) {
    std::cout << "SKIPPED: gpsdecode not found (Debian package gpsd-clients)\n";
    return 77;
  }
  if (!std::filesystem::is_regular_file(sample)) {
    std::cout << "FAILED: " << sample << " not found (the repository's AIS sample: tests/data/ais/)\n";
    return 1;
  }
  const std::string corpus = work + "/ais-gpsdecode-random.nmea";
  std::ofstream(corpus) << RandomCorpus(3000);
  // What `vfleet-ais simulate` sends (common/ais/encoder.cpp) must read the same in gpsd.
  const std::string simulated = work + "/ais-gpsdecode-simulated.nmea";
  std::string ignored;
  if (!Run(Quote(binary) + " simulate --vessels 300 --seed 3 --duration 400 --print --no-pace > " + Quote(simulated) +
               " 2>/dev/null",
           ignored)) {
    std::cout << "FAILED: vfleet-ais simulate did not run\n";
    return 1;
  }

  bool ok = true;
  struct Case {
    std::string name, input, vfleet_flags, gpsd_flags;
    bool all_must_pair;
  };
  const std::vector<Case> cases = {
      {"sample", sample, "", "", false},
      {"sample --split24", sample, "--split24", "-s", false},
      {"random", corpus, "", "", true},
      {"random --split24", corpus, "--split24", "-s", true},
      {"simulated traffic", simulated, "", "", true},
  };
  for (const auto& c : cases) {
    std::string gpsd_out, mine_out;
    if (!Run("gpsdecode -j " + c.gpsd_flags + " < " + Quote(c.input) + " 2>/dev/null", gpsd_out)) {
      std::cout << c.name << ": gpsdecode failed\n";
      return 1;
    }
    if (!Run(Quote(binary) + " decode -q " + c.vfleet_flags + " " + Quote(c.input) + " 2>/dev/null", mine_out)) {
      std::cout << c.name << ": vfleet-ais failed\n";
      return 1;
    }
    const Report r = Compare(c.name, ParseLines(gpsd_out, true), ParseLines(mine_out, false));
    ok = ok && r.mismatches == 0 && r.paired > 0;
    // The sample holds lines gpsd accepts and vfleet refuses by design (missing or damaged
    // checksums and tag blocks, text after the checksum); the random corpus holds none.
    if (c.all_must_pair) ok = ok && r.only_gpsd.empty() && r.only_mine.empty();
    else ok = ok && r.paired * 100 >= r.gpsd * 95;
  }
  std::remove(corpus.c_str());
  std::remove(simulated.c_str());
  std::cout << (ok ? "AGREEMENT" : "DISAGREEMENT") << '\n';
  return ok ? 0 : 1;
}
