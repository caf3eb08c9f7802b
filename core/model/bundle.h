#ifndef STITCHSIM_CORE_MODEL_BUNDLE_H_
#define STITCHSIM_CORE_MODEL_BUNDLE_H_

#include <array>
#include <string>
#include <vector>

namespace stitchsim {

struct SceneSpec;

// A yarn modelled as a bundle of fibres: the chain named `chain` is replaced by `fibres` chains
// (1, 7, 19 or 37: a hexagon of rings 0 .. 3) of radius fibre_radius, each following the
// chain's path at its offset in the cross-section, named "<chain>.f0" .. (node sets
// "<chain>.f<k>.start" and so on). Everything in the scene that names the chain fans out to
// every fibre: node sets "<chain>.<set>" ([[boundary]], [[prescribed]], [[load]], probes),
// [[initial]] and [[contact]] on the chain (a contact's fibre radius becomes the fibre's), and
// the chain in a [[fibre_contact]] list. The chain's area becomes each fibre's, pi r_f^2.
//
// Cross-section: fibre centres on a hexagonal grid, spacing times the fibre diameter apart
// (1 = touching, closed packing; > 1 open packing). `across` lies along the path plane's
// normal b, `out` along the in-plane normal n pointing away from the centre of the path's arcs
// (a yarn over a die: away from the die). columns = false: the hexagon's rows lie across (each
// row in the grooves of the one below); true: turned by 90 degrees, fibres in columns.
// reference: kCentre puts the bundle's centre on the path; kInner its innermost fibres'
// centres (those with the smallest `out`; a bundle resting on a die: the path the one-fibre
// yarn would follow, computed with the fibre radius).
//
// The path must be planar (lines and arcs about parallel axes, no helix) and continue
// tangentially from one piece to the next: each line end is offset with the line's normal, and
// each arc keeps its centre (moved across) and angle, so its radius follows the offset start.
struct BundleSpec {
  enum class Reference { kCentre, kInner };
  std::string chain;
  int fibres = 7;
  double fibre_radius = 0.0;  // [m], > 0
  double spacing = 1.05;      // centre distance / fibre diameter, >= 1
  bool columns = false;
  Reference reference = Reference::kCentre;
};

// Centres (across, out) of a hexagonal bundle of 1, 7, 19 or 37 fibres about its centre [m];
// throws Error for another count.
std::vector<std::array<double, 2>> HexBundle(int fibres, double fibre_radius, double spacing);

// The scene with every bundle expanded (scene.bundles emptied); throws Error naming the
// source, the [[bundle]] and the problem for an unknown chain, a bad count, radius or spacing,
// or a path that is not planar.
SceneSpec ExpandBundles(const SceneSpec& scene);

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_MODEL_BUNDLE_H_
