#include "tune/generation_replay.hpp"

#include <bit>
#include <stdexcept>
#include <string>

namespace smctune {
namespace {

// Thrown out of pagmo when a generation's points are gathered.
struct GenerationGathered {};

}  // namespace

GenerationReplay::GenerationReplay(std::size_t objectives, Commit commit, Prefetch prefetch, Limit limit)
    : objectives_(objectives), commit_(std::move(commit)), prefetch_(std::move(prefetch)), limit_(std::move(limit)) {}

GenerationReplay::Key GenerationReplay::key_of(const std::vector<double>& y) {
  Key k(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) k[i] = std::bit_cast<std::uint64_t>(y[i]);
  return k;
}

pagmo::vector_double GenerationReplay::commit(const pagmo::vector_double& y) {
  Key key = key_of(y);
  pagmo::vector_double f = commit_(y);
  unused_.erase(key);
  committed_.emplace_back(std::move(key), f);
  return f;
}

pagmo::vector_double GenerationReplay::fitness(const pagmo::vector_double& y) {
  const std::size_t k = calls_++;
  if (k < committed_.size()) {
    if (committed_[k].first != key_of(y))
      throw std::logic_error("generation replay: call " + std::to_string(k) +
                             " asks for another point than the run before (the algorithm is not deterministic)");
    return committed_[k].second;
  }
  if (gathering_.empty()) {
    if (ready_.contains(key_of(y))) return commit(y);
    gather_limit_ = limit_(k);
    if (gather_limit_ <= 1) return commit(y);
  }
  gathering_.push_back(y);
  if (gathering_.size() >= gather_limit_) throw GenerationGathered{};
  return pagmo::vector_double(objectives_, 0.0);  // a placeholder: never used past this generation
}

void GenerationReplay::run(const std::function<void()>& procedure) {
  for (;;) {
    calls_ = 0;
    gathering_.clear();
    ++replays_;
    try {
      procedure();
    } catch (const GenerationGathered&) {
    }
    if (gathering_.empty()) return;
    // Each point once (clamping at the box or a copied parent can repeat one).
    std::vector<pagmo::vector_double> points;
    std::set<Key> fresh;
    for (pagmo::vector_double& y : gathering_) {
      Key key = key_of(y);
      if (!ready_.contains(key) && fresh.insert(key).second) points.push_back(std::move(y));
    }
    gathering_.clear();
    prefetch_(points);  // what it throws leaves the replay as it was
    for (const Key& key : fresh) {
      ready_.insert(key);
      unused_.insert(key);
    }
    prefetched_ += points.size();
  }
}

}  // namespace smctune
