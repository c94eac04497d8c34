#pragma once
/** @file Scene.h
 * A simulated world: convex solids with materials, lighting, the robot's route and sensor
 * overrides, loaded from a scene YAML file (format: config/scenes/README.md).
 */
#include <Eigen/Core>
#include <array>
#include <map>
#include <string>
#include <vector>

#include "lsm/sim/ConvexSolid.h"
#include "lsm/sim/Texture.h"

namespace lsm::sim
{
struct Light
{
	Eigen::Vector3d to_sun{0.3, 0.2, 0.93};	 //!< unit vector towards the light (map frame)
	double ambient = 0.45;	//!< share of light that does not depend on orientation, 0..1
};

/** The route: either waypoints driven at constant speed with turns in place, or timed poses. */
struct RouteSpec
{
	std::vector<Eigen::Vector2d> waypoints;	 //!< [m], map frame
	double speed_mps = 0.5;
	double turn_rate_dps = 30.0;  //!< in-place turn rate at waypoints [deg/s]
	double initial_yaw_deg = 0.0;  //!< used only when the route starts with a turn
	std::vector<std::array<double, 4>> poses;  //!< alternative: [t_s, x, y, yaw_deg]
};

struct Scene
{
	std::string name;
	std::string file;  //!< where it was loaded from
	uint32_t seed = 1;
	std::array<double, 4> extent{};	 //!< ground-truth area [x0, y0, x1, y1] [m]
	std::vector<ConvexSolid> solids;
	std::vector<Texture> materials;
	Light light;
	RouteSpec route;
	/** Brightness change along the route: exposure gain = 1 + amplitude * sin(2 pi t / period). */
	double exposure_amplitude = 0.06;
	double exposure_period_s = 9.0;
	/** Sensor parameter overrides: section -> key -> value (same keys as config/sim.ini). */
	std::map<std::string, std::map<std::string, std::string>> sensor_overrides;

	/** Adds a material, returns its index. */
	int addMaterial(Texture&& t);
};

/** Loads and validates a scene file. Throws std::runtime_error naming the file, line and key of
 * the first problem (unknown key or object type, unknown texture, negative size, ...). */
Scene loadScene(const std::string& file);

/** Height below which every ground solid extends (their bottom face) [m]. */
constexpr double kSceneBaseZ = -3.0;

}  // namespace lsm::sim
