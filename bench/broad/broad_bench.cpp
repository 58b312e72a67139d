// BROAD benchmark harness (issue 13): runs one filter at one parameter set over every trial in
// a directory, scores it with BROAD's metric and prints the per-trial table and the means; with
// --sweep, the means (overall and per trial group) for each value of one parameter.
// Usage: bbx_broad_bench [--data DIR] [--filter madgwick|mahony|bbx|bbx-offline]
//                        [--set NAME=VALUE]... [--sweep NAME=V1,V2,...] [--trace TRIAL]
//                        [--list-params]
// Exit codes: 0 done (or skipped: no data), 1 error, 2 usage.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "broad_metric.hpp"
#include "broad_params.hpp"
#include "broad_trial.hpp"

namespace {

using bbx::bench::BroadErrors;

struct Means {
  BroadErrors all;
  std::vector<std::pair<std::string, double>> groups;  ///< group -> mean total
};

Means mean_of(const std::vector<bbx::bench::BroadTrial>& trials, const std::vector<BroadErrors>& e) {
  Means m;
  const char* group_names[] = {"rotation", "translation", "combined", "disturbed_"};
  for (const char* g : group_names) {
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < trials.size(); ++i)
      if (trials[i].name.find(std::string("_") + g) != std::string::npos) sum += e[i].total_deg, ++n;
    if (n > 0) m.groups.emplace_back(g, sum / n);
  }
  for (const auto& x : e) {
    m.all.total_deg += x.total_deg / static_cast<double>(e.size());
    m.all.heading_deg += x.heading_deg / static_cast<double>(e.size());
    m.all.inclination_deg += x.inclination_deg / static_cast<double>(e.size());
  }
  return m;
}

std::vector<BroadErrors> run_all(const std::vector<bbx::bench::BroadTrial>& trials,
                                 const bbx::bench::BenchParams& p) {
  std::vector<BroadErrors> out;
  for (const auto& t : trials)
    out.push_back(bbx::bench::broad_errors(bbx::bench::run_filter(t, p), t.enu_from_sensor, t.movement));
  return out;
}

int usage(const std::string& why) {
  std::fprintf(stderr,
               "%s\nusage: bbx_broad_bench [--data DIR] [--filter madgwick|mahony|bbx|bbx-offline] "
               "[--set NAME=VALUE]... [--sweep NAME=V1,V2,...] [--trace TRIAL] [--list-params]\n",
               why.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) try {
  std::string data = "../shared/broad", sweep, trace;
  bbx::bench::BenchParams p;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--data" && has_value) data = argv[++i];
    else if (a == "--filter" && has_value) p.filter = argv[++i];
    else if (a == "--set" && has_value) bbx::bench::set_param(p, argv[++i]);
    else if (a == "--sweep" && has_value) sweep = argv[++i];
    else if (a == "--trace" && has_value) trace = argv[++i];
    else if (a == "--list-params") {
      for (const auto& n : bbx::bench::param_names(p)) std::printf("%s\n", n.c_str());
      return 0;
    } else return usage("unknown or incomplete option: " + a);
  }
  const auto files = bbx::bench::list_broad_trials(data);
  if (files.empty()) {
    std::printf("BROAD data not found in %s: skipped (see ../shared/broad/README.md)\n", data.c_str());
    return 0;
  }
  std::vector<bbx::bench::BroadTrial> trials;
  for (const auto& f : files) trials.push_back(bbx::bench::read_broad_trial(f));

  if (!trace.empty()) {  // one line per second of the named trial: field and errors
    for (const auto& t : trials)
      if (t.name.find(trace) != std::string::npos) bbx::bench::print_trace(t, bbx::bench::run_filter(t, p));
    return 0;
  }
  if (sweep.empty()) {
    const auto e = run_all(trials, p);
    std::printf("filter %s, %zu trials (%s)\n| trial | total RMSE [deg] | heading [deg] | inclination [deg] |\n|---|---|---|---|\n",
                p.filter.c_str(), trials.size(), data.c_str());
    for (std::size_t i = 0; i < trials.size(); ++i)
      std::printf("| %s | %.2f | %.2f | %.2f |\n", trials[i].name.c_str(), e[i].total_deg,
                  e[i].heading_deg, e[i].inclination_deg);
    const Means m = mean_of(trials, e);
    std::printf("| **mean** | **%.2f** | %.2f | %.2f |\n", m.all.total_deg, m.all.heading_deg,
                m.all.inclination_deg);
    for (const auto& [g, v] : m.groups) std::printf("group %s: mean total %.2f deg\n", g.c_str(), v);
    return 0;
  }
  const auto eq = sweep.find('=');
  if (eq == std::string::npos) return usage("--sweep needs NAME=V1,V2,...");
  const std::string name = sweep.substr(0, eq);
  std::printf("%-12s %8s %8s %8s", name.c_str(), "total", "heading", "incl");
  for (const char* g : {"rotation", "translation", "combined", "disturbed"}) std::printf(" %11s", g);
  std::printf("\n");
  std::size_t from = eq + 1;
  while (from <= sweep.size()) {
    const auto comma = sweep.find(',', from);
    const std::string value = sweep.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
    bbx::bench::set_param(p, name + "=" + value);
    const Means m = mean_of(trials, run_all(trials, p));
    std::printf("%-12s %8.3f %8.3f %8.3f", value.c_str(), m.all.total_deg, m.all.heading_deg,
                m.all.inclination_deg);
    for (const auto& g : m.groups) std::printf(" %11.3f", g.second);
    std::printf("\n");
    std::fflush(stdout);
    if (comma == std::string::npos) break;
    from = comma + 1;
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "bbx_broad_bench: %s\n", e.what());
  return 1;
}
