// Shared by the contacts' broad phases: the key of a uniform grid's cell, and a 3-vector dot.
#ifndef STITCHSIM_CORE_CONTACT_GRID_KEY_H_
#define STITCHSIM_CORE_CONTACT_GRID_KEY_H_

namespace stitchsim::contact_grid {

// Cell (ix, iy, iz) as one 64-bit key: 21 bits each, offset so that |i| < 2^20 is unique.
inline long long CellKey(long long ix, long long iy, long long iz) {
  constexpr long long kOffset = 1 << 20;
  return (ix + kOffset) | ((iy + kOffset) << 21) | ((iz + kOffset) << 42);
}

inline double Dot(const double* a, const double* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

}  // namespace stitchsim::contact_grid

#endif  // STITCHSIM_CORE_CONTACT_GRID_KEY_H_
