#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "SceneObjects.h"
#include "lsm/core/YamlHelpers.h"
#include "lsm/sim/Scene.h"

namespace lsm::sim
{
int Scene::addMaterial(Texture&& t)
{
	materials.push_back(std::move(t));
	return static_cast<int>(materials.size()) - 1;
}

namespace
{
Eigen::Vector3f parseColour(const YamlNode& n, const std::string& key)
{
	const auto c = n.getVector(key, 3);
	for (double v : c)
		if (v < 0 || v > 255) n.fail(key, "colour components must be in 0..255");
	return Eigen::Vector3f(static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]));
}

TextureSpec parseTextureMap(const YamlNode& n, const std::string& sceneDir)
{
	n.requireOnlyKeys({"type", "color", "contrast", "scale_m", "file"});
	TextureSpec t;
	const std::string type = n.getString("type");
	if (!textureFromPreset(type, t))
		n.fail("type", "unknown texture '" + type + "' (known: flat, concrete, asphalt, tiles, grass, wood, wall, image)");
	if (n.has("color")) t.colour_rgb = parseColour(n, "color");
	t.contrast = static_cast<float>(n.getDouble("contrast", t.contrast));
	if (t.contrast < 0 || t.contrast > 5) n.fail("contrast", "must be in 0..5");
	t.scale_m = static_cast<float>(n.getDouble("scale_m", t.scale_m));
	if (!(t.scale_m > 0)) n.fail("scale_m", "must be > 0");
	if (t.type == TextureType::Image)
	{
		const std::filesystem::path f(n.getString("file"));
		t.file = f.is_absolute() ? f.string() : (std::filesystem::path(sceneDir) / f).string();
		if (!std::filesystem::exists(t.file)) n.fail("file", "texture image '" + t.file + "' does not exist");
	}
	return t;
}

void parseRoute(const YamlNode& r, RouteSpec& route)
{
	r.requireOnlyKeys({"waypoints", "speed_mps", "turn_rate_dps", "initial_yaw_deg", "poses"});
	route.speed_mps = r.getDouble("speed_mps", route.speed_mps);
	route.turn_rate_dps = r.getDouble("turn_rate_dps", route.turn_rate_dps);
	route.initial_yaw_deg = r.getDouble("initial_yaw_deg", route.initial_yaw_deg);
	if (!(route.speed_mps > 0)) r.fail("speed_mps", "must be > 0");
	if (!(route.turn_rate_dps > 0)) r.fail("turn_rate_dps", "must be > 0");
	if (r.has("poses"))
	{
		double last_t = -1e300;
		for (const auto& p : r.getMatrix("poses", 4))
		{
			if (!(p[0] > last_t)) r.fail("poses", "times must increase");
			last_t = p[0];
			route.poses.push_back({p[0], p[1], p[2], p[3]});
		}
		if (route.poses.size() < 2) r.fail("poses", "needs at least 2 poses");
	}
	else
	{
		for (const auto& w : r.getMatrix("waypoints", 2)) route.waypoints.emplace_back(w[0], w[1]);
		if (route.waypoints.size() < 2) r.fail("waypoints", "needs at least 2 waypoints");
		for (size_t i = 1; i < route.waypoints.size(); ++i)
			if ((route.waypoints[i] - route.waypoints[i - 1]).norm() < 1e-6) r.fail("waypoints", "two consecutive waypoints coincide");
	}
}

void parseTopLevel(const YamlNode& y, Scene& s)
{
	y.requireOnlyKeys({"name", "description", "seed", "extent", "light", "exposure", "route", "sensors", "textures", "objects"});
	s.name = y.getString("name");
	s.seed = static_cast<uint32_t>(y.getInt("seed", 1));
	const auto e = y.getVector("extent", 4);
	if (!(e[2] > e[0] && e[3] > e[1])) y.fail("extent", "must be [x0, y0, x1, y1] with x1 > x0 and y1 > y0");
	s.extent = {e[0], e[1], e[2], e[3]};
	if (y.has("light"))
	{
		const YamlNode l = y.child("light");
		l.requireOnlyKeys({"azimuth_deg", "elevation_deg", "ambient"});
		const double az = l.getDouble("azimuth_deg", 35) * M_PI / 180, el = l.getDouble("elevation_deg", 60) * M_PI / 180;
		s.light.to_sun = Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
		s.light.ambient = l.getDouble("ambient", s.light.ambient);
		if (s.light.ambient < 0 || s.light.ambient > 1) l.fail("ambient", "must be in 0..1");
	}
	if (y.has("exposure"))
	{
		const YamlNode x = y.child("exposure");
		x.requireOnlyKeys({"amplitude", "period_s"});
		s.exposure_amplitude = x.getDouble("amplitude", s.exposure_amplitude);
		s.exposure_period_s = x.getDouble("period_s", s.exposure_period_s);
		if (s.exposure_amplitude < 0 || s.exposure_amplitude > 0.5) x.fail("amplitude", "must be in 0..0.5");
		if (!(s.exposure_period_s > 0)) x.fail("period_s", "must be > 0");
	}
	parseRoute(y.child("route"), s.route);
	if (y.has("sensors"))
	{
		const YamlNode sn = y.child("sensors");
		for (const auto& sec : sn.keys())
		{
			const YamlNode c = sn.child(sec);
			for (const auto& k : c.keys()) s.sensor_overrides[sec][k] = c.getString(k);
		}
	}
}
}  // namespace

Scene loadScene(const std::string& file)
{
	if (!std::filesystem::exists(file)) throw std::runtime_error("scene file '" + file + "' does not exist");
	const YamlNode y = YamlNode::loadFile(file);
	Scene s;
	s.file = file;
	parseTopLevel(y, s);
	const std::string dir = std::filesystem::path(file).parent_path().string();
	std::map<std::string, TextureSpec> named;
	if (y.has("textures"))
	{
		const YamlNode t = y.child("textures");
		for (const auto& k : t.keys()) named[k] = parseTextureMap(t.child(k), dir);
	}
	uint32_t counter = 0;
	detail::BuildContext ctx{s, [&](const YamlNode& obj, const std::string& key, const std::string& fallback) {
								 TextureSpec spec;
								 if (obj.has(key) && obj.raw()[key].isMap())
									 spec = parseTextureMap(obj.child(key), dir);
								 else
								 {
									 const std::string name = obj.getString(key, fallback);
									 if (named.count(name))
										 spec = named[name];
									 else if (!textureFromPreset(name, spec) || spec.type == TextureType::Image)
										 obj.fail(key, "unknown texture '" + name +
															   "' (a preset: flat, concrete, asphalt, tiles, grass, wood, wall; or a name under 'textures:')");
								 }
								 spec.seed = s.seed * 1000u + (++counter);
								 return s.addMaterial(Texture(spec));
							 }};
	const auto objects = y.sequence("objects");
	if (objects.empty()) y.fail("objects", "a scene needs at least one object");
	for (const auto& o : objects) detail::addSceneObject(o, ctx);
	return s;
}
}  // namespace lsm::sim
