// Shared by the contacts' broad phases: the key of a uniform grid's cell, and a 3-vector dot.
#ifndef STITCHSIM_CORE_CONTACT_GRID_KEY_H_
#define STITCHSIM_CORE_CONTACT_GRID_KEY_H_

namespace stitchsim::contact_grid {

// Cell (ix, iy, iz) as one 64-bit key: 21 bits each, offset so that |i| < 2^20 is unique.
inline long long CellKey(long long ix, long long iy, long long iz) {
  constexpr long long kOffset = 1 << 20;
  return (ix + kOffset) | ((iy + kOffset) << 21) | ((iz + kOffset) << 42);
}

// Calls fn(item) for every item listed in the 27 cells about cell c of `grid` (a map from
// CellKey to a list of ints), cell by cell in a fixed order.
template <class Grid, class Fn>
void ForEachNear(const Grid& grid, const long long* c, Fn&& fn) {
  for (long long dx = -1; dx <= 1; ++dx)
    for (long long dy = -1; dy <= 1; ++dy)
      for (long long dz = -1; dz <= 1; ++dz) {
        auto it = grid.find(CellKey(c[0] + dx, c[1] + dy, c[2] + dz));
        if (it == grid.end()) continue;
        for (int item : it->second) fn(item);
      }
}

inline double Dot(const double* a, const double* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

}  // namespace stitchsim::contact_grid

#endif  // STITCHSIM_CORE_CONTACT_GRID_KEY_H_
