// ScanGeometry: the degeneracy measure on hand-made scans.
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/obs/CObservation2DRangeScan.h>

#include <cmath>

#include "lsm/pose/ScanGeometry.h"

namespace
{
using lsm::pose::ScanGeometry;
using mrpt::math::TPoint2D;

/** Points every `step` metres from a to b. */
void addSegment(std::vector<TPoint2D>& pts, TPoint2D a, TPoint2D b, double step)
{
	const double len = std::hypot(b.x - a.x, b.y - a.y);
	for (double s = 0; s <= len + 1e-9; s += step) pts.emplace_back(a.x + (b.x - a.x) * s / len, a.y + (b.y - a.y) * s / len);
}

TEST(ScanGeometry, ParallelWallsAreACorridorAlongTheirDirection)
{
	// Right wall scanned first (scan order right to left), then the left one; 2 cm spacing.
	std::vector<TPoint2D> pts;
	addSegment(pts, {8, -1.3}, {0.2, -1.3}, 0.02);
	addSegment(pts, {0.2, 1.3}, {8, 1.3}, 0.02);
	const auto r = ScanGeometry::analyze(pts, ScanGeometry::Parameters());
	EXPECT_EQ(r.category, ScanGeometry::Category::CORRIDOR);
	// Every normal is +-y: all information across, none along the walls.
	EXPECT_NEAR(r.eig_max, r.n_normals, 1e-6);
	EXPECT_NEAR(r.eig_min, 0.0, 1e-6);
	EXPECT_NEAR(std::abs(std::cos(r.weak_dir_rad)), 1.0, 1e-6);	 // weak direction = x
	// Ends of the walls have fewer neighbours on one side but still a line.
	EXPECT_GT(r.n_normals, static_cast<int>(pts.size()) - 4);
}

TEST(ScanGeometry, ARoomConstrainsBothDirections)
{
	// Three walls of a 4 m x 3 m room seen from inside: the back wall (normal x) holds 3 m of
	// the 10 m of wall, so eig_min ~ 3/10 of the normals.
	std::vector<TPoint2D> pts;
	addSegment(pts, {0, -1.5}, {3.5, -1.5}, 0.02);
	addSegment(pts, {3.5, -1.5}, {3.5, 1.5}, 0.02);
	addSegment(pts, {3.5, 1.5}, {0, 1.5}, 0.02);
	const auto r = ScanGeometry::analyze(pts, ScanGeometry::Parameters());
	EXPECT_EQ(r.category, ScanGeometry::Category::CONSTRAINED);
	EXPECT_NEAR(r.eig_min / r.n_normals, 3.0 / 10.0, 0.03);
	// The corners are not lines: those points get no normal.
	EXPECT_LT(r.n_normals, static_cast<int>(pts.size()));
}

TEST(ScanGeometry, FewPointsAreOpen)
{
	std::vector<TPoint2D> pts;
	addSegment(pts, {2, -0.2}, {2, 0.2}, 0.02);	 // one small object: 21 points
	const auto r = ScanGeometry::analyze(pts, ScanGeometry::Parameters());
	EXPECT_EQ(r.category, ScanGeometry::Category::OPEN);
	EXPECT_LT(r.n_normals, ScanGeometry::Parameters().min_normals);
}

TEST(ScanGeometry, ScatteredPointsGetNoNormals)
{
	// A zig-zag with 10 cm teeth every 2 cm is not a line at 2 cm RMS.
	std::vector<TPoint2D> pts;
	for (int i = 0; i < 200; ++i) pts.emplace_back(1.0 + 0.1 * (i % 2), -2.0 + 0.02 * i);
	EXPECT_EQ(ScanGeometry::analyze(pts, ScanGeometry::Parameters()).n_normals, 0);
}

TEST(ScanGeometry, ScanOverloadAppliesTheSensorPose)
{
	// A scanner 0.25 m ahead of the robot, facing +x, in a corridor 2.6 m wide: ranges to the
	// walls y = +-1.3; invalid rays and rays at max range are skipped.
	mrpt::obs::CObservation2DRangeScan scan;
	scan.aperture = static_cast<float>(M_PI);
	scan.rightToLeft = true;
	scan.maxRange = 30;
	scan.sensorPose = mrpt::poses::CPose3D(0.25, 0, 0.4, 0, 0, 0);
	const int n = 361;
	scan.resizeScan(n);
	for (int i = 0; i < n; ++i)
	{
		const double a = -M_PI / 2 + M_PI * i / (n - 1);
		const double r = std::abs(std::sin(a)) > 1e-3 ? 1.3 / std::abs(std::sin(a)) : 100.0;
		scan.setScanRange(i, static_cast<float>(std::min(r, 30.0)));
		scan.setScanRangeValidity(i, r < 30.0);
	}
	const auto pts = ScanGeometry::scanPoints(scan);
	ASSERT_FALSE(pts.empty());
	for (const auto& p : pts) EXPECT_NEAR(std::abs(p.y), 1.3, 1e-4);
	EXPECT_NEAR(pts.front().x, 0.25, 1e-4);	 // the first ray points right, from the sensor at x = 0.25
	const auto r = ScanGeometry::analyze(scan, ScanGeometry::Parameters());
	EXPECT_EQ(r.category, ScanGeometry::Category::CORRIDOR);
}

TEST(ScanGeometry, LoadsAndRejectsBadValues)
{
	ScanGeometry::Parameters p;
	mrpt::config::CConfigFileMemory cfg;
	cfg.write("d", "min_normals", 2);
	EXPECT_THROW(p.loadFromConfigFile(cfg, "d"), std::exception);
	cfg.write("d", "min_normals", 25);
	cfg.write("d", "min_constraint", 5.5);
	p.loadFromConfigFile(cfg, "d");
	EXPECT_EQ(p.min_normals, 25);
	EXPECT_DOUBLE_EQ(p.min_constraint, 5.5);
}

}  // namespace
