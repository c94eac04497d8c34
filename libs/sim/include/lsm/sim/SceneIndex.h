#pragma once
/** @file SceneIndex.h
 * Ray casting against a Scene: a uniform 2D grid over the solids' footprints, walked with a DDA,
 * so a ray tests only the solids of the cells it crosses. Read-only after construction:
 * cast() and solidsAt() are safe to call from many threads.
 */
#include <Eigen/Core>
#include <vector>

#include "lsm/sim/Scene.h"

namespace lsm::sim
{
struct SurfaceHit
{
	double t = 0;  //!< distance along the (unit) ray [m]
	int solid = -1;
	int plane = -1;
	Eigen::Vector3d point = Eigen::Vector3d::Zero();
	Eigen::Vector3d normal = Eigen::Vector3d::Zero();
};

class SceneIndex
{
   public:
	/** The scene must outlive the index. */
	explicit SceneIndex(const Scene& scene, double cell_m = 1.0);

	/** Nearest hit of the ray o + t*dir (dir unit) with 0 < t < t_max. */
	bool cast(const Eigen::Vector3d& o, const Eigen::Vector3d& dir, double t_max, SurfaceHit& hit) const;
	/** Brute force over all solids: the reference the tests compare cast() with. */
	bool castBruteForce(const Eigen::Vector3d& o, const Eigen::Vector3d& dir, double t_max, SurfaceHit& hit) const;
	/** Solids whose bounding box covers the grid cell of (x, y); empty outside. */
	const std::vector<int>& solidsAt(double x, double y) const;

	const Scene& scene() const { return scene_; }

   private:
	void fillHit(const Eigen::Vector3d& o, const Eigen::Vector3d& dir, SurfaceHit& hit) const;
	const Scene& scene_;
	double cell_m_;
	double x0_ = 0, y0_ = 0;
	int nx_ = 0, ny_ = 0;
	std::vector<std::vector<int>> cells_;
	std::vector<int> empty_;
};

}  // namespace lsm::sim
