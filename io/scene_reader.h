#ifndef STITCHSIM_IO_SCENE_READER_H_
#define STITCHSIM_IO_SCENE_READER_H_

#include <string>
#include <string_view>

#include "core/model/scene.h"

namespace stitchsim {

// Scene files are TOML. Every key carries its unit in its name (start_mm or start_m,
// youngs_modulus_gpa / _mpa / _pa, force_n or force_mn, ...); the reader converts to SI.
// Tables: [scene] (required), [[chain]] or [[axisym_solid]] (at least one, not both kinds),
// [[bundle]], [[boundary]], [[prescribed]], [[load]], [[initial]], [[rigid]], [[contact]],
// [[fibre_contact]], [body], [solver] (required), [output].
// An [[axisym_solid]] is a structured r-z mesh (r_inner_mm, r_outer_mm, z_bottom_mm, height_mm,
// elements_r, elements_z, grading_r, grading_z) of a foam (material_file, relative to the scene
// file; damage = "on" | "off") or a linear elastic material (youngs_modulus_*, poisson_ratio,
// density_kg_m3), with hourglass and bulk-viscosity settings; node dof x is r, y is z.
//
// A [[chain]] is straight (end_mm) or follows a path of [[chain.path]] pieces written after it,
// each a line (line_to_mm) or an arc (arc_center_mm, arc_axis, arc_angle_deg: right-hand rule
// about the axis); the path is walked to reject zero-length lines and arcs of zero radius.
// A [[rigid]] is a plane (point_mm, normal), a cylinder (axis_start_mm, axis_end_mm, radius_mm;
// a sphere when the axis ends coincide) or a needle revolved about y (tip = "blunt" | "cone" |
// "ogive", radius_mm, tip_length_mm, fillet_mm, tip_radius_mm, tip_y_mm, length_mm), optionally
// moving (displacement_mm, amplitude, start_s, end_s as in [[prescribed]], or velocity_m_s with
// ramp_s: constant speed after a smooth start). A [[contact]] with node_set instead of chain
// is node-to-surface contact of a solid's nodes (friction, penalty_factor default 0.1,
// stick_factor, damping_ratio). A [[contact]] joins one chain and one rigid (variant,
// fibre_radius_mm, friction, penalty_factor, stick_factor); each (chain, rigid) pair at most once.
//
// Node-set names are not checked here (BuildModel does that); chain and rigid names are (unique,
// [A-Za-z0-9_]+), and so are the chains named by [[initial]] and [[contact]] and the rigids named
// by [[contact]].
//
// Every user error throws Error with a message of the form
//   <file>: <table>: key '<key>' = <value as written>: <what is allowed>
// e.g. "scenes/a.toml: [[chain]] #1 'yarn': key 'area_mm2' = -0.5: must be > 0 (cross-section
// area)". Detected: TOML syntax errors (with line:column), unknown keys and tables (listing the
// allowed ones), missing required keys, two unit variants of one quantity, wrong types,
// out-of-range and non-finite values, invalid enumeration strings (listing the allowed values).

// Reads a scene file (TOML). Throws Error naming the file, key, value and what is allowed.
SceneSpec ReadScene(const std::string& path);

// Same, from text; source_name is used in messages and stored in SceneSpec::source.
SceneSpec ParseScene(std::string_view toml_text, const std::string& source_name);

}  // namespace stitchsim

#endif  // STITCHSIM_IO_SCENE_READER_H_
