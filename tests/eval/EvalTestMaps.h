#pragma once
#include "../common/TempDirTest.h"
/** @file EvalTestMaps.h  Hand-made maps shared by the eval tests. */
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "lsm/core/SafetyMapFiles.h"

namespace lsm::eval::test
{
/** A map from rows of digits written north up (first string = northern row, iy = height - 1). */
inline SafetyMapData makeMap(const std::vector<std::string>& rowsNorthUp, double res_m = 0.05, double ox_m = 0,
							 double oy_m = 0)
{
	SafetyMapData m;
	m.geom.height = static_cast<int>(rowsNorthUp.size());
	m.geom.width = m.geom.height ? static_cast<int>(rowsNorthUp[0].size()) : 0;
	m.geom.resolution_m = res_m;
	m.geom.origin_x_m = ox_m;
	m.geom.origin_y_m = oy_m;
	m.labels.resize(m.geom.cellCount());
	for (int iy = 0; iy < m.geom.height; ++iy)
		for (int ix = 0; ix < m.geom.width; ++ix)
			m.labels[m.geom.linear(ix, iy)] = static_cast<uint8_t>(rowsNorthUp[m.geom.height - 1 - iy][ix] - '0');
	return m;
}

/** Sets the visible layer from rows of '0'/'1' written north up. */
inline void setVisible(SafetyMapData& m, const std::vector<std::string>& rowsNorthUp)
{
	m.visible.resize(m.geom.cellCount());
	for (int iy = 0; iy < m.geom.height; ++iy)
		for (int ix = 0; ix < m.geom.width; ++ix)
			m.visible[m.geom.linear(ix, iy)] = rowsNorthUp[m.geom.height - 1 - iy][ix] == '1' ? 1 : 0;
}

/** The 4x4 ground truth of the hand-computed tests (origin (1.0, 2.0), 5 cm cells):
 *   north  2 2 1 1     visible 1 1 1 1
 *          3 4 1 1             1 1 1 1
 *          1 1 1 0             1 1 1 1
 *   south  1 1 0 0             0 1 1 0
 * 16 cells; 2 not visible ((0,0), (3,0)); of the 14 visible, 2 are UNKNOWN in the truth ((3,1),
 * (2,0)) -> 12 scored: 4 unsafe ((0,3)=2, (1,3)=2, (0,2)=3, (1,2)=4) and 8 safe. */
inline SafetyMapData handTruth()
{
	SafetyMapData gt = makeMap({"2211", "3411", "1110", "1100"}, 0.05, 1.0, 2.0);
	setVisible(gt, {"1111", "1111", "1111", "0110"});
	gt.method = "ground_truth";
	return gt;
}

/** The 4x4 prediction on the same grid:
 *   north  2 1 1 2
 *          0 4 1 0
 *          1 1 3 1
 *   south  4 0 2 1
 * On the 12 scored cells: unsafe (0,3) 2->2 hazard, (1,3) 2->1 missed, (0,2) 3->0 unknown,
 * (1,2) 4->4 hazard; safe: 4 predicted GROUND ((2,3), (2,2), (0,1), (1,1)), 2 hazards ((3,3)=2,
 * (2,1)=3), 2 UNKNOWN ((3,2), (1,0)). The unscored cells hold hazards that must not count. */
inline SafetyMapData handPrediction(double ox_m = 1.0, double oy_m = 2.0)
{
	SafetyMapData m = makeMap({"2112", "0410", "1131", "4021"}, 0.05, ox_m, oy_m);
	m.method = "cs";
	m.frames = 7;
	return m;
}

/** The shared per-test temporary folder fixture (tests/common). */
using TempDirTest = lsm::test::TempDirTest;

}  // namespace lsm::eval::test
