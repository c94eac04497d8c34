// Scene-object builders: every object type of config/scenes/README.md becomes ConvexSolids.
#include "SceneObjects.h"

#include <cmath>
#include <random>

namespace lsm::sim::detail
{
namespace
{
using Eigen::Vector2d;
using Eigen::Vector3d;
constexpr double kDeg = M_PI / 180.0;

Vector2d vec2(const YamlNode& o, const std::string& key)
{
	const auto v = o.getVector(key, 2);
	return {v[0], v[1]};
}
double positive(const YamlNode& o, const std::string& key, double def)
{
	const double v = o.getDouble(key, def);
	if (!(v > 0)) o.fail(key, "must be > 0 (a size or count)");
	return v;
}
double positive(const YamlNode& o, const std::string& key)
{
	const double v = o.getDouble(key);
	if (!(v > 0)) o.fail(key, "must be > 0 (a size or count)");
	return v;
}

void push(Scene& s, ConvexSolid&& c, const std::string& kind)
{
	c.kind = kind;
	s.solids.push_back(std::move(c));
}

/** A box spanning the segment a->b horizontally (thickness across), z0..z1. */
ConvexSolid segmentBox(const Vector2d& a, const Vector2d& b, double thickness, double z0, double z1, int mat)
{
	const Vector2d m = (a + b) / 2, d = b - a;
	return ConvexSolid::box({m.x(), m.y(), (z0 + z1) / 2}, {d.norm(), thickness, z1 - z0}, std::atan2(d.y(), d.x()), mat);
}

Vector2d segmentEnd(const YamlNode& o, const Vector2d& from)
{
	const Vector2d to = vec2(o, "to");
	if ((to - from).norm() < 1e-3) o.fail("to", "must differ from 'from'");
	return to;
}

void addGround(const YamlNode& o, BuildContext& c)
{
	o.requireOnlyKeys({"type", "rect", "polygon", "height", "texture"});
	const double h = o.getDouble("height", 0.0);
	const int mat = c.material(o, "texture", "concrete");
	std::vector<Vector2d> poly;
	if (o.has("rect"))
	{
		const auto r = o.getVector("rect", 4);
		if (!(r[2] > r[0] && r[3] > r[1])) o.fail("rect", "must be [x0, y0, x1, y1] with x1 > x0 and y1 > y0");
		poly = {{r[0], r[1]}, {r[2], r[1]}, {r[2], r[3]}, {r[0], r[3]}};
	}
	else
	{
		for (const auto& p : o.getMatrix("polygon", 2)) poly.emplace_back(p[0], p[1]);
		if (poly.size() < 3) o.fail("polygon", "needs at least 3 corners");
		double area = 0;
		for (size_t i = 0; i < poly.size(); ++i)
		{
			const auto &a = poly[i], &b = poly[(i + 1) % poly.size()];
			area += a.x() * b.y() - b.x() * a.y();
		}
		if (area < 0) std::reverse(poly.begin(), poly.end());
		for (size_t i = 0; i < poly.size(); ++i)
		{
			const Vector2d e1 = poly[(i + 1) % poly.size()] - poly[i], e2 = poly[(i + 2) % poly.size()] - poly[(i + 1) % poly.size()];
			if (e1.x() * e2.y() - e1.y() * e2.x() < -1e-9) o.fail("polygon", "must be convex (split it into several ground objects)");
		}
	}
	if (h <= kSceneBaseZ) o.fail("height", "must be above the scene base " + std::to_string(kSceneBaseZ) + " m");
	push(c.scene, ConvexSolid::prism(poly, kSceneBaseZ, h, mat), "ground");
}

void addBox(const YamlNode& o, BuildContext& c)
{
	o.requireOnlyKeys({"type", "center", "size", "base_z", "yaw_deg", "texture", "top_texture"});
	const Vector2d ctr = vec2(o, "center");
	const auto sz = o.getVector("size", 3);
	for (double v : sz)
		if (!(v > 0)) o.fail("size", "every size must be > 0");
	const double z0 = o.getDouble("base_z", 0.0);
	ConvexSolid b = ConvexSolid::box({ctr.x(), ctr.y(), z0 + sz[2] / 2}, {sz[0], sz[1], sz[2]}, o.getDouble("yaw_deg", 0) * kDeg,
									 c.material(o, "texture", "wood"));
	if (o.has("top_texture")) b.setTopMaterial(c.material(o, "top_texture", "wood"));
	push(c.scene, std::move(b), "box");
}

void addWall(const YamlNode& o, BuildContext& c)
{
	o.requireOnlyKeys({"type", "from", "to", "thickness", "height", "base_z", "texture"});
	const Vector2d a = vec2(o, "from"), b = segmentEnd(o, a);
	const double z0 = o.getDouble("base_z", 0.0);
	push(c.scene, segmentBox(a, b, positive(o, "thickness", 0.15), z0, z0 + positive(o, "height", 2.5), c.material(o, "texture", "wall")), "wall");
}

void addRamp(const YamlNode& o, BuildContext& c)
{
	o.requireOnlyKeys({"type", "from", "to", "width", "z_from", "z_to", "texture"});
	const Vector2d a = vec2(o, "from"), b = segmentEnd(o, a);
	const Vector2d d = b - a;
	push(c.scene, ConvexSolid::wedge(a, std::atan2(d.y(), d.x()), d.norm(), positive(o, "width"), o.getDouble("z_from"), o.getDouble("z_to"),
									 kSceneBaseZ, c.material(o, "texture", "concrete")),
		 "ramp");
}

void addStairs(const YamlNode& o, BuildContext& c)
{
	o.requireOnlyKeys({"type", "from", "direction_deg", "width", "count", "rise", "run", "z_start", "landing_m", "texture"});
	const Vector2d a = vec2(o, "from");
	const double dir = o.getDouble("direction_deg", 0) * kDeg, w = positive(o, "width"), run = positive(o, "run", 0.30);
	const int n = static_cast<int>(positive(o, "count"));
	const double rise = o.getDouble("rise"), z0 = o.getDouble("z_start", 0.0), landing = o.getDouble("landing_m", 1.5);
	if (std::abs(rise) < 1e-3) o.fail("rise", "must be non-zero (negative for stairs going down)");
	if (landing < 0) o.fail("landing_m", "must be >= 0");
	const int mat = c.material(o, "texture", "concrete");
	const Vector2d u(std::cos(dir), std::sin(dir));
	for (int k = 0; k < n; ++k)
	{
		const double len = run + (k == n - 1 ? landing : 0.0);
		const Vector2d s0 = a + u * (k * run), s1 = s0 + u * len;
		push(c.scene, segmentBox(s0, s1, w, kSceneBaseZ, z0 + (k + 1) * rise, mat), "stairs");
	}
}

void addCurb(const YamlNode& o, BuildContext& c)
{
	o.requireOnlyKeys({"type", "from", "to", "width", "height", "texture"});
	const Vector2d a = vec2(o, "from"), b = segmentEnd(o, a);
	push(c.scene, segmentBox(a, b, positive(o, "width", 0.15), kSceneBaseZ, o.getDouble("height"), c.material(o, "texture", "concrete")), "curb");
}

void addTable(const YamlNode& o, BuildContext& c)
{
	o.requireOnlyKeys({"type", "center", "size", "height", "top_thickness", "leg_size", "yaw_deg", "base_z", "texture"});
	const Vector2d ctr = vec2(o, "center");
	const auto sz = o.getVector("size", 2);
	if (!(sz[0] > 0 && sz[1] > 0)) o.fail("size", "every size must be > 0");
	const double h = positive(o, "height", 0.74), th = positive(o, "top_thickness", 0.04), leg = positive(o, "leg_size", 0.05);
	const double yaw = o.getDouble("yaw_deg", 0) * kDeg, z0 = o.getDouble("base_z", 0.0);
	if (th >= h) o.fail("top_thickness", "must be smaller than the height");
	const int mat = c.material(o, "texture", "wood");
	push(c.scene, ConvexSolid::box({ctr.x(), ctr.y(), z0 + h - th / 2}, {sz[0], sz[1], th}, yaw, mat), "table");
	const double cy = std::cos(yaw), sy = std::sin(yaw);
	for (int i : {-1, 1})
		for (int j : {-1, 1})
		{
			const double lx = i * (sz[0] / 2 - leg), ly = j * (sz[1] / 2 - leg);
			const Vector3d p(ctr.x() + cy * lx - sy * ly, ctr.y() + sy * lx + cy * ly, z0 + (h - th) / 2);
			push(c.scene, ConvexSolid::box(p, {leg, leg, h - th}, yaw, mat), "table");
		}
}

void addChair(const YamlNode& o, BuildContext& c)
{
	o.requireOnlyKeys({"type", "center", "yaw_deg", "seat_size", "seat_height", "back_height", "texture"});
	const Vector2d ctr = vec2(o, "center");
	const double yaw = o.getDouble("yaw_deg", 0) * kDeg, s = positive(o, "seat_size", 0.45);
	const double sh = positive(o, "seat_height", 0.45), bh = positive(o, "back_height", 0.9);
	const int mat = c.material(o, "texture", "wood");
	push(c.scene, ConvexSolid::box({ctr.x(), ctr.y(), sh - 0.02}, {s, s, 0.04}, yaw, mat), "chair");
	const double cy = std::cos(yaw), sy = std::sin(yaw), leg = 0.04;
	for (int i : {-1, 1})
		for (int j : {-1, 1})
		{
			const double lx = i * (s / 2 - leg), ly = j * (s / 2 - leg);
			push(c.scene, ConvexSolid::box({ctr.x() + cy * lx - sy * ly, ctr.y() + sy * lx + cy * ly, (sh - 0.04) / 2}, {leg, leg, sh - 0.04}, yaw, mat), "chair");
		}
	const double bx = -(s / 2 - 0.02);
	push(c.scene, ConvexSolid::box({ctr.x() + cy * bx, ctr.y() + sy * bx, (sh + bh) / 2}, {0.04, s, bh - sh}, yaw, mat), "chair");
}

void addRailing(const YamlNode& o, BuildContext& c)
{
	o.requireOnlyKeys({"type", "from", "to", "height", "base_z", "post_spacing", "post_size", "rail_size", "mid_rail", "texture"});
	const Vector2d a = vec2(o, "from"), b = segmentEnd(o, a);
	const double h = positive(o, "height", 0.95), z0 = o.getDouble("base_z", 0.0), sp = positive(o, "post_spacing", 1.2);
	const double ps = positive(o, "post_size", 0.05), rs = positive(o, "rail_size", 0.05);
	const int mat = c.material(o, "texture", "flat");
	const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / sp)));
	for (int k = 0; k <= n; ++k)
	{
		const Vector2d p = a + (b - a) * (double(k) / n);
		push(c.scene, ConvexSolid::box({p.x(), p.y(), z0 + h / 2}, {ps, ps, h}, std::atan2((b - a).y(), (b - a).x()), mat), "railing");
	}
	push(c.scene, segmentBox(a, b, rs, z0 + h - rs, z0 + h, mat), "railing");
	if (o.getBool("mid_rail", true)) push(c.scene, segmentBox(a, b, rs * 0.6, z0 + h / 2 - rs * 0.3, z0 + h / 2 + rs * 0.3, mat), "railing");
}

void addFence(const YamlNode& o, BuildContext& c)
{
	o.requireOnlyKeys({"type", "from", "to", "height", "base_z", "picket_spacing", "picket_width", "rail_size", "texture"});
	const Vector2d a = vec2(o, "from"), b = segmentEnd(o, a);
	const double h = positive(o, "height", 1.2), z0 = o.getDouble("base_z", 0.0);
	const double sp = positive(o, "picket_spacing", 0.12), pw = positive(o, "picket_width", 0.04), rs = positive(o, "rail_size", 0.05);
	if (pw >= sp) o.fail("picket_width", "must be smaller than picket_spacing");
	const int mat = c.material(o, "texture", "wood");
	const Vector2d d = b - a;
	const int n = std::max(1, static_cast<int>(std::floor(d.norm() / sp)));
	for (int k = 0; k <= n; ++k)
	{
		const Vector2d p = a + d.normalized() * (k * sp);
		push(c.scene, ConvexSolid::box({p.x(), p.y(), z0 + h / 2}, {pw, 0.025, h}, std::atan2(d.y(), d.x()), mat), "fence");
	}
	for (double zr : {0.15, h - 0.2}) push(c.scene, segmentBox(a, b, rs, z0 + zr, z0 + zr + rs, mat), "fence");
}

ConvexSolid octagon(const Vector2d& ctr, double r, double z0, double z1, int mat)
{
	std::vector<Vector2d> poly;
	for (int k = 0; k < 8; ++k) poly.emplace_back(ctr.x() + r * std::cos(k * M_PI / 4), ctr.y() + r * std::sin(k * M_PI / 4));
	return ConvexSolid::prism(poly, z0, z1, mat);
}

void addPole(const YamlNode& o, BuildContext& c)
{
	o.requireOnlyKeys({"type", "center", "radius", "height", "base_z", "texture"});
	const double z0 = o.getDouble("base_z", 0.0);
	push(c.scene, octagon(vec2(o, "center"), positive(o, "radius", 0.05), z0, z0 + positive(o, "height", 2.5), c.material(o, "texture", "flat")), "pole");
}

void addPlanter(const YamlNode& o, BuildContext& c)
{
	o.requireOnlyKeys({"type", "center", "size", "height", "wall_thickness", "soil_depth", "plants", "yaw_deg", "texture", "soil_texture"});
	const Vector2d ctr = vec2(o, "center");
	const auto sz = o.getVector("size", 2);
	if (!(sz[0] > 0.3 && sz[1] > 0.3)) o.fail("size", "every size must be > 0.3 m");
	const double h = positive(o, "height", 0.45), wt = positive(o, "wall_thickness", 0.08), sd = o.getDouble("soil_depth", 0.05);
	const double yaw = o.getDouble("yaw_deg", 0) * kDeg;
	const int plants = o.getInt("plants", 6);
	if (plants < 0) o.fail("plants", "must be >= 0");
	const int wall = c.material(o, "texture", "concrete"), soil = c.material(o, "soil_texture", "grass");
	const double cy = std::cos(yaw), sy = std::sin(yaw);
	auto at = [&](double lx, double ly) { return Vector2d(ctr.x() + cy * lx - sy * ly, ctr.y() + sy * lx + cy * ly); };
	for (int i : {-1, 1})
	{
		const Vector2d p = at(i * (sz[0] - wt) / 2, 0), q = at(0, i * (sz[1] - wt) / 2);
		push(c.scene, ConvexSolid::box({p.x(), p.y(), h / 2}, {wt, sz[1], h}, yaw, wall), "planter");
		push(c.scene, ConvexSolid::box({q.x(), q.y(), h / 2}, {sz[0] - 2 * wt, wt, h}, yaw, wall), "planter");
	}
	push(c.scene, ConvexSolid::box({ctr.x(), ctr.y(), (h - sd) / 2}, {sz[0] - 2 * wt, sz[1] - 2 * wt, h - sd}, yaw, soil), "planter");
	std::mt19937 rng(c.scene.seed * 7 + static_cast<uint32_t>(c.scene.solids.size()));
	std::uniform_real_distribution<double> ux(-(sz[0] / 2 - wt - 0.1), sz[0] / 2 - wt - 0.1), uy(-(sz[1] / 2 - wt - 0.1), sz[1] / 2 - wt - 0.1);
	std::uniform_real_distribution<double> uh(0.2, 0.7), ur(0.04, 0.12);
	for (int k = 0; k < plants; ++k)
	{
		const Vector2d p = at(ux(rng), uy(rng));
		push(c.scene, octagon(p, ur(rng), h - sd, h - sd + uh(rng), soil), "planter");
	}
}

void addDoorFrame(const YamlNode& o, BuildContext& c)
{
	o.requireOnlyKeys({"type", "center", "yaw_deg", "width", "height", "post_size", "base_z", "texture"});
	const Vector2d ctr = vec2(o, "center");
	const double yaw = o.getDouble("yaw_deg", 0) * kDeg, w = positive(o, "width", 0.9), h = positive(o, "height", 2.1);
	const double ps = positive(o, "post_size", 0.1), z0 = o.getDouble("base_z", 0.0);
	const int mat = c.material(o, "texture", "wood");
	const Vector2d across(-std::sin(yaw), std::cos(yaw));
	for (int i : {-1, 1})
	{
		const Vector2d p = ctr + across * (i * (w + ps) / 2);
		push(c.scene, ConvexSolid::box({p.x(), p.y(), z0 + h / 2}, {ps, ps, h}, yaw, mat), "door_frame");
	}
	push(c.scene, ConvexSolid::box({ctr.x(), ctr.y(), z0 + h + ps / 2}, {ps, w + 2 * ps, ps}, yaw, mat), "door_frame");
}
}  // namespace

const char* objectTypeList() { return "ground, box, wall, ramp, stairs, curb, table, chair, railing, fence, pole, planter, door_frame"; }

void addSceneObject(const YamlNode& o, BuildContext& c)
{
	using Fn = void (*)(const YamlNode&, BuildContext&);
	static const std::pair<const char*, Fn> builders[] = {
		{"ground", addGround}, {"box", addBox},			{"wall", addWall},	   {"ramp", addRamp},	  {"stairs", addStairs},
		{"curb", addCurb},	   {"table", addTable},		{"chair", addChair},   {"railing", addRailing}, {"fence", addFence},
		{"pole", addPole},	   {"planter", addPlanter}, {"door_frame", addDoorFrame}};
	const std::string type = o.getString("type");
	for (const auto& [name, fn] : builders)
		if (type == name) return fn(o, c);
	o.fail("type", "unknown object type '" + type + "' (known: " + objectTypeList() + ")");
}
}  // namespace lsm::sim::detail
