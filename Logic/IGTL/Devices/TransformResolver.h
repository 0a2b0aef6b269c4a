#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "Core/Geometry/TransformName.h"
#include "IGTL/Devices/DeviceSource.h"
#include "IO/Config/PlusConfiguration.h"

namespace emtrust {

// How to compute one requested transform, as PLUS's transform repository does it: a chain of
// hops between frames, each a transform the source measures or a fixed CoordinateDefinition,
// used as it is or inverted. `hops` are in the order they apply to a point.
struct TransformChain {
  struct Hop {
    std::string name;  // "ProbeToTracker"
    bool measured = true;
    Eigen::Matrix4d fixed = Eigen::Matrix4d::Identity();  // when not measured
    bool inverted = false;
  };
  TransformName target;
  std::vector<Hop> hops;

  // "ProbeToReference = inverse(ReferenceToTracker) * ProbeToTracker"
  std::string Describe() const;
};

// The chain's matrix in one sample. `valid` follows PLUS: every measured hop has a valid status.
struct ChainValue {
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();
  bool valid = true;
};

// Finds chains through the graph whose edges are the source's transforms and the fixed ones
// (any number of hops, shortest first, measured transforms preferred on a tie).
class TransformResolver {
 public:
  TransformResolver(std::vector<std::string> measured, std::vector<CoordinateDefinition> fixed);

  // Throws InputError naming `where`, the target and what is available when no chain exists.
  TransformChain Resolve(const TransformName& target, const std::string& where) const;

 private:
  struct Edge {
    std::string from;
    std::string to;
    TransformChain::Hop hop;  // maps `from` to `to` when not inverted
  };
  std::string Available() const;

  std::vector<Edge> edges_;
};

// UpdateTransform's check: a definition between two frames that had none must not join frames
// that `measured` and `previous` already connect, which would make a loop in the transform graph
// (PLUS keeps it a tree) and silently replace a computed transform such as ProbeToReference.
// Throws InputError naming the transform and the chain it already has.
void RequireNoNewLoop(const std::vector<std::string>& measured,
                      const std::vector<CoordinateDefinition>& previous,
                      const std::vector<CoordinateDefinition>& updated);

// The chain's product for one sample; nullopt when a measured hop is absent from it.
std::optional<ChainValue> Evaluate(const TransformChain& chain, const DeviceSample& sample);

}  // namespace emtrust
