#pragma once
/** @file ConvexSolid.h
 * The one geometric primitive of lsm-sim: a convex polyhedron given as an intersection of
 * half-spaces n·x <= d (map frame, metres). Boxes, wedges (ramps), octagonal poles, slabs are all
 * ConvexSolids, so ray casting, laser simulation and ground truth share one exact intersection.
 */
#include <Eigen/Core>
#include <string>
#include <vector>

namespace lsm::sim
{
struct HalfSpace
{
	Eigen::Vector3d n;	//!< outward unit normal
	double d = 0;  //!< n·x <= d inside
	int material = 0;  //!< material of the face on this plane
};

struct RayHit
{
	double t = 0;  //!< ray parameter of the entry point
	int plane = -1;	 //!< index of the entry face
};

class ConvexSolid
{
   public:
	/** @name Construction @{ */
	/** An axis-aligned box in its own frame, rotated by yaw about z around its centre. */
	static ConvexSolid box(const Eigen::Vector3d& centre, const Eigen::Vector3d& size, double yaw_rad, int material);
	/** A vertical prism over a convex CCW polygon footprint, from z0 to z1. */
	static ConvexSolid prism(const std::vector<Eigen::Vector2d>& polygon_ccw, double z0, double z1, int material);
	/** A ramp: rectangle of length `length` from bottom-edge centre `from` along `dir_rad`, width
	 * `width`; top surface rises linearly from z_from to z_to; bottom at z_base. */
	static ConvexSolid wedge(const Eigen::Vector2d& from, double dir_rad, double length, double width, double z_from,
							 double z_to, double z_base, int material);
	/** @} */

	void addPlane(const Eigen::Vector3d& n, double d, int material);
	/** Sets the material of the upward-facing faces (n.z > 0.5). */
	void setTopMaterial(int material);

	/** Entry hit of the ray o + t*dir with t in (t_min, t_max); false if it misses or starts inside. */
	bool intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& dir, double t_min, double t_max, RayHit& hit) const;
	/** z-interval of the vertical line through (x, y) inside the solid; false if it misses. */
	bool verticalInterval(double x, double y, double& z_lo, double& z_hi) const;
	/** Index of the plane that bounds the top at (x, y) (the one with the lowest upper bound). */
	int topPlaneAt(double x, double y) const;

	const std::vector<HalfSpace>& planes() const { return planes_; }
	const Eigen::Vector3d& aabbMin() const { return min_; }
	const Eigen::Vector3d& aabbMax() const { return max_; }
	/** Sets the bounding box (the builders do it; needed for acceleration and tests). */
	void setAabb(const Eigen::Vector3d& mn, const Eigen::Vector3d& mx) { min_ = mn, max_ = mx; }

	std::string kind;  //!< scene object type it came from ("box", "ramp", ...), for messages

   private:
	std::vector<HalfSpace> planes_;
	Eigen::Vector3d min_ = Eigen::Vector3d::Zero(), max_ = Eigen::Vector3d::Zero();
};

}  // namespace lsm::sim
