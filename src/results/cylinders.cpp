// SPDX-License-Identifier: BSD-3-Clause
#include "swz/cylinders.h"

#include <algorithm>
#include <deque>

#include "common/demand.h"
#include "swz/angles.h"

namespace swz {
namespace {

SwzCylinder Make(const std::vector<double>& z_m, double radius_rad, int first, int last) {
  SwzCylinder c;
  c.radius_rad = radius_rad;
  c.first = first;
  c.last = last;
  c.z_min_m = z_m[first];
  c.z_max_m = z_m[last];
  return c;
}

}  // namespace

double SwzCylinder::volume_rad2_m() const {
  return kPi * radius_rad * radius_rad * height_m();
}

std::optional<SwzCylinder> LargestVolumeCylinder(const std::vector<double>& z_m,
                                                 const std::vector<double>& radius_rad) {
  SWZ_DEMAND(z_m.size() == radius_rad.size());
  SWZ_DEMAND(std::is_sorted(z_m.begin(), z_m.end()));
  const int n = static_cast<int>(radius_rad.size());
  // left[k], right[k]: the widest interval around k on which every radius is >= radius[k].
  std::vector<int> left(n), right(n), stack;
  for (int k = 0; k < n; ++k) {
    while (!stack.empty() && radius_rad[stack.back()] >= radius_rad[k]) stack.pop_back();
    left[k] = stack.empty() ? 0 : stack.back() + 1;
    stack.push_back(k);
  }
  stack.clear();
  for (int k = n - 1; k >= 0; --k) {
    while (!stack.empty() && radius_rad[stack.back()] >= radius_rad[k]) stack.pop_back();
    right[k] = stack.empty() ? n - 1 : stack.back() - 1;
    stack.push_back(k);
  }
  std::optional<SwzCylinder> best;
  for (int k = 0; k < n; ++k) {
    if (!(radius_rad[k] > 0)) continue;
    const SwzCylinder c = Make(z_m, radius_rad[k], left[k], right[k]);
    if (c.height_m() > 0 && (!best || c.volume_rad2_m() > best->volume_rad2_m())) best = c;
  }
  return best;
}

std::optional<SwzCylinder> LargestRadiusForHeight(const std::vector<double>& z_m,
                                                  const std::vector<double>& radius_rad, double height_m) {
  SWZ_DEMAND(z_m.size() == radius_rad.size());
  SWZ_DEMAND(std::is_sorted(z_m.begin(), z_m.end()));
  const int n = static_cast<int>(radius_rad.size());
  std::optional<SwzCylinder> best;
  std::deque<int> window;  // indices of increasing radius: the front is the window's minimum
  int first = 0;
  for (int last = 0; last < n; ++last) {
    while (!window.empty() && radius_rad[window.back()] >= radius_rad[last]) window.pop_back();
    window.push_back(last);
    // Shrink from the left while the window stays tall enough.
    while (first < last && z_m[last] - z_m[first + 1] >= height_m * (1 - 1e-12)) {
      ++first;
      while (window.front() < first) window.pop_front();
    }
    if (z_m[last] - z_m[first] < height_m * (1 - 1e-12)) continue;
    const double r = radius_rad[window.front()];
    if (r > 0 && (!best || r > best->radius_rad)) best = Make(z_m, r, first, last);
  }
  return best;
}

std::optional<SwzCylinder> TallestForRadius(const std::vector<double>& z_m,
                                            const std::vector<double>& radius_rad, double radius_rad_min) {
  SWZ_DEMAND(z_m.size() == radius_rad.size());
  SWZ_DEMAND(std::is_sorted(z_m.begin(), z_m.end()));
  const int n = static_cast<int>(radius_rad.size());
  std::optional<SwzCylinder> best;
  for (int k = 0; k < n;) {
    if (!(radius_rad[k] >= radius_rad_min)) {
      ++k;
      continue;
    }
    int end = k;
    while (end + 1 < n && radius_rad[end + 1] >= radius_rad_min) ++end;
    const SwzCylinder c = Make(z_m, radius_rad_min, k, end);
    if (!best || c.height_m() > best->height_m()) best = c;
    k = end + 1;
  }
  return best;
}

}  // namespace swz
