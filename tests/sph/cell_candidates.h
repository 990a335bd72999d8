#pragma once
// The neighbours of point i that a cell list's candidates give, for the
// cell-list tests (test_cell_list.cpp, test_periodic.cpp): every candidate
// within radius (minimum image on the box's periodic axes), sorted, after
// checking that the candidate ranges come in sorted-position order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "sph/cell_list.h"

namespace foisph::sph {

inline std::vector<std::uint32_t> neighbours_from_cells(const CellList& cells, const std::vector<Vec3>& x,
                                                        std::size_t i, double radius, const PeriodicBox& box = {}) {
  std::uint32_t previous_end = 0;
  cells.for_each_candidate_range(x[i], [&](std::uint32_t begin, std::uint32_t end) {
    EXPECT_LE(previous_end, begin) << "candidate ranges out of order";
    previous_end = end;
  });
  std::vector<std::uint32_t> found;
  cells.for_each_candidate(x[i], [&](std::uint32_t j) {
    if (j != i && box.minimum_image(x[j] - x[i]).squaredNorm() < radius * radius) found.push_back(j);
  });
  std::sort(found.begin(), found.end());
  EXPECT_TRUE(std::adjacent_find(found.begin(), found.end()) == found.end()) << "candidate visited twice";
  return found;
}

}  // namespace foisph::sph
