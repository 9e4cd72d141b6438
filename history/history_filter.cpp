#include "history_filter.h"

#include <algorithm>
#include <cctype>
#include <set>

namespace busboy {
namespace {

bool containsIgnoringCase(const std::string& text, const std::string& part) {
  const auto lower = [](char c) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  };
  return std::search(text.begin(), text.end(), part.begin(), part.end(),
                     [&](char a, char b) { return lower(a) == lower(b); }) != text.end();
}

}  // namespace

bool HistoryFilter::matches(const RunSummary& run) const {
  if (policy && run.policy != *policy) return false;
  if (tier && run.tier.value_or(kNoTier) != *tier) return false;
  if (!scene.empty() && !containsIgnoringCase(run.table_label, scene)) return false;
  if (simulated && run.simulated != *simulated) return false;
  if (status && run.status != *status) return false;
  if (source && run.source != *source) return false;
  if (from_day || to_day) {
    if (!run.day) return false;  // a run whose time cannot be read is outside every range
    if (from_day && *run.day < *from_day) return false;
    if (to_day && *run.day > *to_day) return false;
  }
  return true;
}

std::vector<std::size_t> applyFilter(const std::vector<RunSummary>& runs,
                                     const HistoryFilter& filter) {
  std::vector<std::size_t> shown;
  shown.reserve(runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (filter.matches(runs[i])) shown.push_back(i);
  }
  return shown;
}

FilterChoices filterChoices(const std::vector<RunSummary>& runs) {
  std::set<std::string> policies;
  std::set<int> tiers;
  std::set<std::string> statuses;
  std::set<std::string> sources;
  bool untiered = false;
  FilterChoices c;
  for (const RunSummary& r : runs) {
    policies.insert(r.policy);
    if (r.tier) {
      tiers.insert(*r.tier);
    } else {
      untiered = true;
    }
    statuses.insert(r.status);
    sources.insert(r.source);
    if (r.day) {
      c.first_day = std::min(c.first_day.value_or(*r.day), *r.day);
      c.last_day = std::max(c.last_day.value_or(*r.day), *r.day);
    }
  }
  c.policies.assign(policies.begin(), policies.end());
  c.tiers.assign(tiers.begin(), tiers.end());
  if (untiered) c.tiers.push_back(kNoTier);
  c.statuses.assign(statuses.begin(), statuses.end());
  c.sources.assign(sources.begin(), sources.end());
  return c;
}

}  // namespace busboy
