// next_state() against SAFETY.md's "Transition table (machine-checked)", read from the source
// tree (SATYRR_SAFETY_MD): every state against every combination of the verdicts' values. A row
// changed in SAFETY.md, or a change of the code, fails here.
#include "satyrr/robot/safety/state_table.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace satyrr::robot::safety {
namespace {

using S = SafetyState;
using R = SafetyReason;

constexpr std::array kStates = {S::kIdle,     S::kBalancing, S::kTeleoperated, S::kDegraded,
                                S::kSafeStop, S::kFallen,    S::kFaulted,      S::kEstopped};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& s, const std::string& sep) {
  std::vector<std::string> out;
  std::size_t at = 0;
  for (;;) {
    const auto next = s.find(sep, at);
    out.push_back(trim(s.substr(at, next == std::string::npos ? std::string::npos : next - at)));
    if (next == std::string::npos) return out;
    at = next + sep.size();
  }
}

bool state_named(const std::string& name, S& s) {
  for (S c : kStates) {
    if (name == to_string(c)) {
      s = c;
      return true;
    }
  }
  return false;
}

bool reason_named(const std::string& words, R& r) {
  for (std::uint32_t i = 0; i < 64; ++i) {
    if (words == to_string(static_cast<R>(i)) && words != "unknown") {
      r = static_cast<R>(i);
      return true;
    }
  }
  return false;
}

// The verdicts a row may name: a boolean reading and, for some, the reason they carry.
const std::array<const char*, 13> kVerdictNames = {
    "always",        "estop", "keep_balancing", "fault", "fallen",         "controller_ready",
    "balance_start", "arm",   "link_bad",       "stop",  "link_recovered", "fall_cleared",
    "fault_cleared"};

bool holds(const std::string& name, const Verdicts& v) {
  if (name == "always") return true;
  if (name == "estop") return v.estop != R::kNone;
  if (name == "keep_balancing") return v.keep_balancing;
  if (name == "fault") return v.fault != R::kNone;
  if (name == "fallen") return v.fallen;
  if (name == "controller_ready") return v.controller_ready;
  if (name == "balance_start") return v.balance_start != R::kNone;
  if (name == "arm") return v.arm;
  if (name == "link_bad") return v.link_bad != R::kNone;
  if (name == "stop") return v.stop != R::kNone;
  if (name == "link_recovered") return v.link_recovered;
  if (name == "fall_cleared") return v.fall_cleared;
  if (name == "fault_cleared") return v.fault_cleared;
  return false;
}

bool carried(const std::string& name, const Verdicts& v, R& r) {
  if (name == "estop")
    r = v.estop;
  else if (name == "fault")
    r = v.fault;
  else if (name == "balance_start")
    r = v.balance_start;
  else if (name == "link_bad")
    r = v.link_bad;
  else if (name == "stop")
    r = v.stop;
  else
    return false;
  return true;
}

struct Term {
  std::string name;
  bool negated = false;
};

struct Row {
  int rank = 0;
  std::string text;
  std::uint32_t from = 0;  // bit per state
  std::vector<Term> when;
  S to = S::kIdle;
  bool transition = true;  // reason "-": the state stays
  std::string carried;     // "=verdict": the reason the verdict carries
  R reason = R::kNone;
};

std::uint32_t bit(S s) { return 1u << static_cast<unsigned>(s); }

// Parses the rows between the state-table markers; a malformed row is a test failure.
std::vector<Row> read_table(const std::string& path) {
  std::ifstream f(path);
  EXPECT_TRUE(f) << path << ": cannot open";
  std::vector<Row> rows;
  std::string line;
  bool in = false;
  int line_no = 0;
  while (std::getline(f, line)) {
    ++line_no;
    if (line.find("<!-- state-table:begin -->") != std::string::npos) {
      in = true;
      continue;
    }
    if (line.find("<!-- state-table:end -->") != std::string::npos) break;
    if (!in || line.rfind("|", 0) != 0 || line.rfind("| rank", 0) == 0 ||
        line.rfind("|---", 0) == 0)
      continue;
    const std::string where = path + ":" + std::to_string(line_no) + ": ";
    std::vector<std::string> cols = split(line.substr(1, line.rfind('|') - 1), "|");
    if (cols.size() != 5) {
      ADD_FAILURE() << where << "expected 5 columns (rank, from, when, to, reason): " << line;
      continue;
    }
    Row r;
    r.text = line;
    r.rank = std::stoi(cols[0]);
    EXPECT_EQ(r.rank, static_cast<int>(rows.size()) + 1) << where << "ranks count 1, 2, ...";
    std::string from = cols[1];
    bool but = false;
    if (from == "any") {
      for (S s : kStates) r.from |= bit(s);
    } else {
      if (from.rfind("any but ", 0) == 0) {
        but = true;
        from = from.substr(8);
      }
      std::uint32_t named = 0;
      for (const std::string& n : split(from, ",")) {
        S s{};
        if (!state_named(n, s)) ADD_FAILURE() << where << "unknown state '" << n << "'";
        named |= bit(s);
      }
      r.from = but ? (0xFFu & ~named) : named;
    }
    for (const std::string& t : split(cols[2], "&")) {
      Term term;
      term.negated = !t.empty() && t[0] == '!';
      term.name = trim(term.negated ? t.substr(1) : t);
      bool known = false;
      for (const char* n : kVerdictNames) known = known || term.name == n;
      if (!known) ADD_FAILURE() << where << "unknown verdict '" << term.name << "'";
      r.when.push_back(term);
    }
    if (!state_named(cols[3], r.to)) ADD_FAILURE() << where << "unknown state '" << cols[3] << "'";
    if (cols[4] == "-") {
      r.transition = false;
    } else if (cols[4].rfind("=", 0) == 0) {
      r.carried = cols[4].substr(1);
      R probe{};
      if (!carried(r.carried, Verdicts{}, probe))
        ADD_FAILURE() << where << "'" << r.carried << "' carries no reason";
    } else if (!reason_named(cols[4], r.reason)) {
      ADD_FAILURE() << where << "unknown reason '" << cols[4] << "'";
    }
    rows.push_back(r);
  }
  return rows;
}

// The table's answer: the first row that matches, or -1 (the state stays).
int first_match(const std::vector<Row>& rows, S s, const Verdicts& v) {
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    if (!(r.from & bit(s))) continue;
    bool all = true;
    for (const Term& t : r.when) all = all && (holds(t.name, v) != t.negated);
    if (all) return static_cast<int>(i);
  }
  return -1;
}

Transition expected(const std::vector<Row>& rows, int row, S s, const Verdicts& v) {
  if (row < 0) return {s, R::kNone};
  const Row& r = rows[static_cast<std::size_t>(row)];
  if (!r.transition) return {r.to, R::kNone};
  R why = r.reason;
  if (!r.carried.empty()) carried(r.carried, v, why);
  return {r.to, why};
}

// Every value each verdict can take (the reasons its maker gives).
const std::vector<R> kEstop = {R::kNone, R::kEstopHmi, R::kEstopLocal};
const std::vector<R> kFault = {R::kNone,     R::kCanBusOff,       R::kMotorSilent,
                               R::kImuStale, R::kTorqueLimitHeld, R::kSpeedLimitHeld};
const std::vector<R> kStart = {R::kNone, R::kControllerReady, R::kOperatorEnable};
const std::vector<R> kLinkBad = {R::kNone, R::kLinkLossHigh, R::kLatencyHigh};
const std::vector<R> kStop = {R::kNone,
                              R::kSessionEnded,
                              R::kSessionTimedOut,
                              R::kCommandStale,
                              R::kCommandNonFinite,
                              R::kCommandOutOfRange,
                              R::kOperatorCheckinLost};

template <class F>
std::uint64_t for_every_verdict(F&& f) {
  std::uint64_t n = 0;
  const bool b[2] = {false, true};
  for (R estop : kEstop)
    for (bool keep : b)
      for (R fault : kFault)
        for (bool fallen : b)
          for (bool ready : b)
            for (R start : kStart)
              for (bool arm : b)
                for (R link_bad : kLinkBad)
                  for (R stop : kStop)
                    for (bool recovered : b)
                      for (bool fall_cleared : b)
                        for (bool fault_cleared : b) {
                          Verdicts v;
                          v.estop = estop;
                          v.keep_balancing = keep;
                          v.fault = fault;
                          v.fallen = fallen;
                          v.controller_ready = ready;
                          v.balance_start = start;
                          v.arm = arm;
                          v.link_bad = link_bad;
                          v.stop = stop;
                          v.link_recovered = recovered;
                          v.fall_cleared = fall_cleared;
                          v.fault_cleared = fault_cleared;
                          f(v);
                          ++n;
                        }
  return n;
}

TEST(StateTable,
     when_every_state_meets_every_combination_of_verdicts_expect_the_transition_safety_md_gives) {
  const std::vector<Row> rows = read_table(SATYRR_SAFETY_MD);
  ASSERT_FALSE(rows.empty()) << SATYRR_SAFETY_MD << ": no rows between the state-table markers";
  std::vector<std::uint64_t> decided(rows.size(), 0);
  std::uint64_t cases = 0;
  std::uint64_t mismatches = 0;
  for (S s : kStates) {
    for_every_verdict([&](const Verdicts& v) {
      ++cases;
      const int row = first_match(rows, s, v);
      if (row >= 0) ++decided[static_cast<std::size_t>(row)];
      const Transition want = expected(rows, row, s, v);
      const Transition got = next_state(s, v);
      if (got.to == want.to && got.reason == want.reason) return;
      if (++mismatches <= 5) {
        ADD_FAILURE() << "from " << to_string(s) << " (estop " << to_string(v.estop) << ", fault "
                      << to_string(v.fault) << ", fallen " << v.fallen << ", ready "
                      << v.controller_ready << ", start " << to_string(v.balance_start) << ", arm "
                      << v.arm << ", link_bad " << to_string(v.link_bad) << ", stop "
                      << to_string(v.stop) << ", recovered " << v.link_recovered << ", keep "
                      << v.keep_balancing << ", fall_cleared " << v.fall_cleared
                      << ", fault_cleared " << v.fault_cleared << "): SAFETY.md "
                      << (row < 0 ? std::string("no row (stays)")
                                  : rows[static_cast<std::size_t>(row)].text)
                      << " -> " << to_string(want.to) << " / " << to_string(want.reason)
                      << "; next_state -> " << to_string(got.to) << " / " << to_string(got.reason);
      }
    });
  }
  EXPECT_EQ(mismatches, 0u) << "of " << cases << " (state, verdicts) cases";
  for (std::size_t i = 0; i < rows.size(); ++i)
    EXPECT_GT(decided[i], 0u) << "row never decides (shadowed by the rows above it): "
                              << rows[i].text;
  std::printf("state table: %zu rows, %llu (state, verdicts) cases, %llu mismatches\n", rows.size(),
              static_cast<unsigned long long>(cases), static_cast<unsigned long long>(mismatches));
}

}  // namespace
}  // namespace satyrr::robot::safety
