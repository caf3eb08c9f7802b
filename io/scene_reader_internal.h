// Internal to io/scene_reader.cc and io/scene_reader_contact.cc, not part of the public API
// (io/scene_reader.h): what the readers of the general scene tables (scene_reader.cc) and of the
// geometry and contact tables ([[chain.path]], [[rigid]], [[contact]]; scene_reader_contact.cc)
// share. Include it from no other file.

#ifndef STITCHSIM_IO_SCENE_READER_INTERNAL_H_
#define STITCHSIM_IO_SCENE_READER_INTERNAL_H_

#include <toml++/toml.h>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "core/model/scene.h"
#include "io/toml_table.h"

namespace stitchsim::scene_reader_internal {

// Defined in scene_reader.cc.

// The end point of a straight [[chain]] (end_mm, end_m).
extern const Units kEndUnits;
// The displacement of a [[prescribed]] node set or of a moving [[rigid]] (displacement_mm, _m).
extern const Units kDisplacementUnits;
// Young's modulus of a [[chain]] or an elastic [[axisym_solid]] (youngs_modulus_gpa, _mpa, _pa).
extern const Units kModulusUnits;

std::string Str(std::string_view s);

// A chain or rigid name: non-empty, [A-Za-z0-9_]+.
bool IsChainName(std::string_view s);

// The label of an entry of an array of tables: "[[chain]] #1" (index counts from 0).
std::string Label(std::string_view table, std::size_t index);

// The label of an entry of a named table: "[[chain]] #1 'yarn'" (the name only when it is a
// string, so that the label can be made before the name is checked).
std::string NamedLabel(const toml::table& tt, std::string_view table, std::size_t index);

// value (of key) must be one of names, the names of the [[table]] entries.
void RequireDefined(const Table& t, std::string_view key, const std::string& value,
                    const Keys& names, std::string_view table);

// start_s and end_s of an amplitude, in 0 .. kMaxTime; ramp: end_s is required and > start_s.
void ReadTimeWindow(Table& t, bool ramp, const std::string& amplitude, Amplitude* a);

// Plausible ranges shared by the scene tables (SI), wide enough for anything a user of ABAQUS or
// LS-DYNA would model; the table of every key is in docs/scenes.md, "Plausible ranges".
inline constexpr double kMaxCoordinate = 1e3;  // |x|, |y|, |z| of a point [m]
inline constexpr double kMaxLength = 1e3;      // a length, size or displacement [m]
inline constexpr double kMaxTime = 1e6;        // a time of an amplitude or a ramp [s]
inline constexpr double kMaxSpeed = 1e4;       // a speed [m/s]

// p (a point, what it is) has every coordinate in -kMaxCoordinate .. kMaxCoordinate m.
void RequirePoint(const Table& t, const Given<Vec3>& p, const std::string& what);

// v (of key: a direction, what it is) has a length in 1e-6 .. 1e6; only its direction is used,
// and outside that range its length under- or overflows.
void RequireDirection(const Table& t, std::string_view key, const Vec3& v, const std::string& what);

// The length |v| of v (in SI, of key) is at most max; else message, e.g. "|F| must be in 0 ..
// 1e9 N (force on each node of the set)".
void RequireMagnitude(const Table& t, std::string_view key, const Vec3& v, double max,
                      const std::string& message);

// Defined in scene_reader_contact.cc.

// The pieces of a chain's path (the key 'path' of its table chain, written [[chain.path]]), walked
// from start to check that no piece is degenerate.
std::vector<PathSegment> ReadPath(const Source& src, const Table& chain, const toml::node& path,
                                  const std::string& chain_label, const Given<Vec3>& start);

// [[rigid]] entry index; previous are the rigids read before it (names must be unique).
RigidSpec ReadRigid(const Source& src, const toml::table& tt, std::size_t index,
                    const std::vector<RigidSpec>& previous);

// [[contact]] entry index; scene holds the chains, the rigids and the contacts read before it.
ContactSpec ReadContact(const Source& src, const toml::table& tt, std::size_t index,
                        const SceneSpec& scene);
// [[fibre_contact]] entry index; scene holds the chains read before it.
FibreContactSpec ReadFibreContact(const Source& src, const toml::table& tt, std::size_t index,
                                  const SceneSpec& scene);

// [[bundle]] entry index; scene holds the chains and the bundles read before it.
BundleSpec ReadBundle(const Source& src, const toml::table& tt, std::size_t index,
                      const SceneSpec& scene);

// Defined in scene_reader_solid.cc.

// [[axisym_solid]] entry index; scene holds the chains and solids read before it. The material
// file is read (relative to the scene file's folder) and checked here.
// [[solid]]: a 3D solid of hexahedra (io/scene_reader_solid.cc).
HexSolidSpec ReadHexSolid(const Source& src, const toml::table& tt, std::size_t index,
                          const SceneSpec& scene);
// [[surface_contact]]: chains on a [[solid]]'s boundary (io/scene_reader_contact.cc).
SurfaceContactSpec ReadSurfaceContact(const Source& src, const toml::table& tt, std::size_t index,
                                      const SceneSpec& scene);
AxisymSolidSpec ReadAxisymSolid(const Source& src, const toml::table& tt, std::size_t index,
                                const SceneSpec& scene);

}  // namespace stitchsim::scene_reader_internal

#endif  // STITCHSIM_IO_SCENE_READER_INTERNAL_H_
