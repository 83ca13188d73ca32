#include "contact_log.hpp"

#include <algorithm>

namespace wfsim::sim {

std::uint64_t pairKey(int a, int b, int box) {
  const std::uint64_t second = b >= 0 ? static_cast<std::uint64_t>(b)
                                      : (std::uint64_t{1} << 31) | static_cast<unsigned>(box);
  return (static_cast<std::uint64_t>(a) << 32) | second;
}

void ContactLog::observe(std::uint64_t key, double t, const ContactRecord& sample) {
  auto [it, fresh] = open_.try_emplace(key);
  Open& o = it->second;
  if (fresh) {
    o.record = sample;
    o.record.start = t;
  } else if (sample.maxDepth > o.record.maxDepth) {
    o.record.maxDepth = sample.maxDepth;
    o.record.position = sample.position;
    o.record.wallCell = sample.wallCell;
  }
  o.record.end = t;
  o.lastSample = sample_;
}

void ContactLog::endSample() {
  for (auto it = open_.begin(); it != open_.end();) {
    if (it->second.lastSample != sample_) {
      closed_.push_back(it->second.record);
      it = open_.erase(it);
    } else {
      ++it;
    }
  }
  ++sample_;
}

std::vector<ContactRecord> ContactLog::finish() {
  for (auto& [key, o] : open_) closed_.push_back(o.record);
  open_.clear();
  std::sort(closed_.begin(), closed_.end(), [](const ContactRecord& x, const ContactRecord& y) {
    if (x.start != y.start) return x.start < y.start;
    if (x.a != y.a) return x.a < y.a;
    if (x.b != y.b) return x.b < y.b;
    return x.wallCell < y.wallCell;
  });
  return std::move(closed_);
}

}  // namespace wfsim::sim
