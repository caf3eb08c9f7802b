#ifndef STITCHSIM_CORE_MODEL_CHAIN_PATH_H_
#define STITCHSIM_CORE_MODEL_CHAIN_PATH_H_

#include <vector>

#include "core/model/scene.h"

namespace stitchsim {

// Length of a chain's path [m]: |end - start| when the path is empty, else the sum of its line
// lengths and arc lengths (radius * angle, or hypot(radius * angle, advance) for a helix).
double PathLength(const ChainSpec& chain);

// The chain's elements + 1 node positions, equally spaced in arc length along the path, the
// first at start [m]. Arc nodes lie on the arc. Throws Error for a zero-length piece or an arc
// whose start lies on its axis.
std::vector<Vec3> PathPoints(const ChainSpec& chain, const std::string& source);

// The pieces of a chain's path resolved (a straight chain is one line): each piece's start and
// end point [m] and unit tangent there, and for an arc its unit axis (the turning sense by the
// right-hand rule). Throws Error like PathPoints.
struct PathPiece {
  PathSegment::Kind kind = PathSegment::Kind::kLine;
  Vec3 start{}, end{};
  Vec3 tangent_start{}, tangent_end{};
  Vec3 axis{};  // kArc
  double advance = 0.0;
};
std::vector<PathPiece> PathPieces(const ChainSpec& chain, const std::string& source);

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_MODEL_CHAIN_PATH_H_
