#pragma once
/** @file ScanGeometry.h
 * How well one 2D laser scan constrains a translation: the degeneracy test of lsm's ICP-SLAM.
 *
 * Every scan point gets a normal from a line fitted to its neighbours along the scan (the points
 * within `normal_radius_m`, in scan order); points whose neighbourhood is not a line (corners,
 * clutter, isolated returns) get none. The translation information of a point-to-line match is
 * then A = sum n n^T (2 x 2, robot frame): its eigenvalues count, in "points", how many normals
 * lie along each eigen-direction (they sum to the number of normals). Two parallel walls give
 * one eigenvalue near zero along the walls (a corridor); too few normals means the scan sees
 * little at all (an open plaza).
 *
 * Plain value types and a pure function; thread-safe.
 */
#include <mrpt/config/CLoadableOptions.h>
#include <mrpt/math/TPoint2D.h>

#include <string>
#include <vector>

namespace mrpt::obs
{
class CObservation2DRangeScan;
}

namespace lsm::pose
{
class ScanGeometry
{
   public:
	/** [pose_degeneracy] section of config/pose.ini; field name = .ini key. */
	struct Parameters : mrpt::config::CLoadableOptions
	{
		double normal_radius_m = 0.20;	//!< neighbourhood half-length along the scan for a normal [m], (0, 2]
		int normal_min_points = 4;	//!< points a neighbourhood needs (incl. the point), [3, 100]
		double normal_max_rms_m = 0.02;	 //!< line-fit RMS above which a point gets no normal [m], > 0
		int min_normals = 40;  //!< fewer normals: the scan constrains nothing (OPEN), [3, 100000]
		double min_constraint = 12.0;  //!< eigenvalue below which a direction is unconstrained [points], >= 0

		void loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section) override;
		void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
	};

	enum class Category
	{
		CONSTRAINED,  //!< both translation directions constrained
		CORRIDOR,  //!< one direction unconstrained (parallel walls)
		OPEN  //!< too few normals (little seen at all)
	};

	struct Result
	{
		int n_points = 0;  //!< valid points analysed
		int n_normals = 0;	//!< points with a normal
		double eig_min = 0;	 //!< smallest eigenvalue of sum n n^T [points]
		double eig_max = 0;	 //!< largest eigenvalue [points]
		double weak_dir_rad = 0;  //!< robot-frame angle of the eigenvector of eig_min [rad]
		Category category = Category::OPEN;
		std::vector<mrpt::math::TPoint2D> normal_points;  //!< the points that got a normal (robot frame)
		std::vector<mrpt::math::TPoint2D> normals;	//!< their unit normals (robot frame, sign arbitrary)
	};

	/** Analyses points in the robot frame, ordered along the scan (as a 2D scanner returns them). */
	static Result analyze(const std::vector<mrpt::math::TPoint2D>& points_robot, const Parameters& p);
	/** Analyses the valid rays of a scan (sensorPose applied, so the result is in the robot frame). */
	static Result analyze(const mrpt::obs::CObservation2DRangeScan& scan, const Parameters& p);
	/** Robot-frame points of the valid rays of `scan`, in scan order. */
	static std::vector<mrpt::math::TPoint2D> scanPoints(const mrpt::obs::CObservation2DRangeScan& scan);
};

/** "CONSTRAINED", "CORRIDOR" or "OPEN". */
const char* toString(ScanGeometry::Category c);

}  // namespace lsm::pose
