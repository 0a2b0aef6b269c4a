#include "IGTL/Devices/TransformResolver.h"

#include <Eigen/LU>
#include <algorithm>
#include <map>
#include <queue>

#include "Core/Geometry/InputError.h"

namespace emtrust {

std::string TransformChain::Describe() const {
  std::string text = target.ToString() + " =";
  if (hops.empty()) return text + " identity";
  // Written as a product: the hop applied last stands first.
  for (auto it = hops.rbegin(); it != hops.rend(); ++it) {
    text += (it == hops.rbegin() ? " " : " * ");
    text += it->inverted ? "inverse(" + it->name + ")" : it->name;
  }
  return text;
}

TransformResolver::TransformResolver(std::vector<std::string> measured,
                                     std::vector<CoordinateDefinition> fixed) {
  for (const std::string& name : measured) {
    TransformName parsed;
    // A recorded field that is not "AToB" cannot join frames; it is still served by name.
    if (!TransformName::TryParse(name, &parsed)) continue;
    edges_.push_back({parsed.from, parsed.to, {name, true, Eigen::Matrix4d::Identity(), false}});
  }
  for (const CoordinateDefinition& d : fixed) {
    edges_.push_back({d.from, d.to, {d.from + "To" + d.to, false, d.matrix, false}});
  }
}

TransformChain TransformResolver::Resolve(const TransformName& target,
                                          const std::string& where) const {
  // Breadth-first from target.from; `reached[frame]` is the hop that first got there and the
  // frame it came from. Edges are tried in order, so measured ones win a tie.
  std::map<std::string, std::pair<std::string, TransformChain::Hop>> reached;
  std::queue<std::string> frontier;
  frontier.push(target.from);
  reached[target.from] = {};
  while (!frontier.empty() && reached.count(target.to) == 0) {
    const std::string frame = frontier.front();
    frontier.pop();
    for (const Edge& e : edges_) {
      const bool forward = e.from == frame;
      if (!forward && e.to != frame) continue;
      const std::string& next = forward ? e.to : e.from;
      if (reached.count(next) != 0) continue;
      TransformChain::Hop hop = e.hop;
      hop.inverted = !forward;
      reached[next] = {frame, hop};
      frontier.push(next);
    }
  }
  if (reached.count(target.to) == 0) {
    throw InputError(where, target.ToString(), "a transform computable from " + Available(),
                     "no path between frames " + target.from + " and " + target.to);
  }
  TransformChain chain{target, {}};
  for (std::string frame = target.to; frame != target.from; frame = reached[frame].first) {
    chain.hops.insert(chain.hops.begin(), reached[frame].second);
  }
  return chain;
}

std::string TransformResolver::Available() const {
  std::string measured;
  std::string fixed;
  for (const Edge& e : edges_) {
    std::string& list = e.hop.measured ? measured : fixed;
    list += (list.empty() ? "" : ", ") + e.hop.name;
  }
  return "the source's transforms (" + (measured.empty() ? "none" : measured) +
         ") and CoordinateDefinitions (" + (fixed.empty() ? "none" : fixed) + ")";
}

void RequireNoNewLoop(const std::vector<std::string>& measured,
                      const std::vector<CoordinateDefinition>& previous,
                      const std::vector<CoordinateDefinition>& updated) {
  const auto joins = [](const CoordinateDefinition& a, const CoordinateDefinition& b) {
    return (a.from == b.from && a.to == b.to) || (a.from == b.to && a.to == b.from);
  };
  const TransformResolver resolver(measured, previous);
  for (const CoordinateDefinition& d : updated) {
    const bool known = std::any_of(previous.begin(), previous.end(),
                                   [&](const CoordinateDefinition& p) { return joins(p, d); });
    if (known) continue;
    std::optional<TransformChain> existing;
    try {
      existing = resolver.Resolve({d.from, d.to}, "UpdateTransform");
    } catch (const InputError&) {
      continue;  // frames not yet joined: the new definition joins them
    }
    throw InputError("UpdateTransform", d.from + "To" + d.to,
                     "a CoordinateDefinition or a transform between frames not yet joined",
                     "a transform already computed as " + existing->Describe());
  }
}

std::optional<ChainValue> Evaluate(const TransformChain& chain, const DeviceSample& sample) {
  ChainValue value;
  for (const TransformChain::Hop& hop : chain.hops) {
    Eigen::Matrix4d m = hop.fixed;
    if (hop.measured) {
      const DeviceTransform* found = nullptr;
      for (const DeviceTransform& t : sample.transforms) {
        if (t.name == hop.name) found = &t;
      }
      if (found == nullptr) return std::nullopt;
      m = found->matrix;
      value.valid = value.valid && IsValid(found->status);
    }
    // Calibrations carry pixel scaling, so a general inverse, not a rigid one.
    value.matrix = (hop.inverted ? Eigen::Matrix4d(m.inverse()) : m) * value.matrix;
  }
  return value;
}

}  // namespace emtrust
