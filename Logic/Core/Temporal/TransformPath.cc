#include "Core/Temporal/TransformPath.h"

#include <Eigen/LU>

#include "Core/Geometry/InputError.h"

namespace emtrust {
namespace {

// A stored transform read in either direction: `edge.name` maps `from` to `to`.
struct Edge {
  TransformName name;
  TransformStep step;
};

std::vector<Edge> EdgesOf(const std::vector<std::string>& available) {
  std::vector<Edge> edges;
  for (const std::string& text : available) {
    TransformName name;
    if (!TransformName::TryParse(text, &name)) continue;  // not a transform (PLUS allows others)
    edges.push_back({name, {text, false}});
    edges.push_back({name.Inverse(), {text, true}});
  }
  return edges;
}

std::string List(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text.empty() ? "none" : text;
}

}  // namespace

std::string TransformPath::Describe() const {
  std::string text = target.ToString() + " =";
  for (std::size_t i = 0; i < steps.size(); ++i) {
    text += (i == 0 ? " " : " * ");
    text += steps[i].inverted ? "inverse(" + steps[i].name + ")" : steps[i].name;
  }
  return text;
}

TransformPath FindTransformPath(const std::string& target,
                                const std::vector<std::string>& available) {
  const TransformName wanted = TransformName::Parse(target);
  const std::vector<Edge> edges = EdgesOf(available);
  for (const Edge& edge : edges) {  // direct before inverse: EdgesOf lists it first
    if (edge.name == wanted) return {wanted, {edge.step}};
  }
  std::vector<TransformPath> found;
  for (const Edge& first : edges) {  // wanted = second · first, through first.name.to
    if (first.name.from != wanted.from || first.name.to == wanted.to) continue;
    for (const Edge& second : edges) {
      if (second.name.from == first.name.to && second.name.to == wanted.to) {
        found.push_back({wanted, {second.step, first.step}});
      }
    }
  }
  if (found.size() == 1) return found.front();
  const std::string problem =
      found.empty() ? "not stored, nor its inverse, nor a product of two "
                      "stored transforms through a common frame"
                    : "ambiguous: " + found[0].Describe() + " or " + found[1].Describe();
  throw InputError("transform " + target + ": " + problem + " (stored: " + List(available) + ")");
}

std::optional<Eigen::Matrix4d> Evaluate(const TransformPath& path, const TransformLookup& lookup) {
  Eigen::Matrix4d product = Eigen::Matrix4d::Identity();
  for (const TransformStep& step : path.steps) {
    const Eigen::Matrix4d* matrix = lookup(step.name);
    if (matrix == nullptr) return std::nullopt;
    // The general inverse, not the rigid one: a stored matrix may carry a scale (ImageToProbe).
    product = product * (step.inverted ? Eigen::Matrix4d(matrix->inverse()) : *matrix);
  }
  return product;
}

}  // namespace emtrust
