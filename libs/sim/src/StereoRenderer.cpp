#include "lsm/sim/StereoRenderer.h"

#include <algorithm>

#include "lsm/core/ParallelFor.h"
#include <array>
#include <cmath>
#include <limits>

namespace lsm::sim
{
StereoRenderer::StereoRenderer(const SceneIndex& index, const StereoParams& params)
	: index_(index), p_(params), f_px_(params.focalPx()), cx_((params.width - 1) / 2.0), cy_((params.height - 1) / 2.0)
{
}

mrpt::img::TCamera StereoRenderer::camera() const
{
	mrpt::img::TCamera c;
	c.ncols = static_cast<uint32_t>(p_.width);
	c.nrows = static_cast<uint32_t>(p_.height);
	c.fx(f_px_);
	c.fy(f_px_);
	c.cx(cx_);
	c.cy(cy_);
	c.dist.fill(0);
	c.focalLengthMeters = 0.004;
	return c;
}

Eigen::Vector3f StereoRenderer::shadeRay(const Eigen::Vector3d& o, const Eigen::Vector3d& dir, double pixel_angle, int& hit_id,
										 SurfaceHit* hit_out) const
{
	SurfaceHit h;
	if (!index_.cast(o, dir, p_.max_range_m, h))
	{
		hit_id = -1;
		if (hit_out) hit_out->solid = -1;
		const float e = static_cast<float>(std::clamp(dir.z(), 0.0, 1.0));
		return Eigen::Vector3f(196, 212, 232) * (1 - e) + Eigen::Vector3f(120, 160, 215) * e;
	}
	const Scene& sc = index_.scene();
	const auto& plane = sc.solids[h.solid].planes()[h.plane];
	hit_id = h.solid * 64 + h.plane;
	double u, v;
	if (std::abs(h.normal.z()) > 0.7)
		u = h.point.x(), v = h.point.y();
	else
	{
		const Eigen::Vector2d t(-h.normal.y(), h.normal.x());
		u = (h.point.x() * t.x() + h.point.y() * t.y()) / std::max(1e-9, t.norm()), v = h.point.z();
	}
	const double cosi = std::abs(h.normal.dot(dir));
	const double fp = h.t * pixel_angle / std::max(0.2, cosi);
	const Eigen::Vector3f albedo = sc.materials[plane.material].evaluate(u, v, fp);
	const double lambert = std::max(0.0, h.normal.dot(sc.light.to_sun));
	const float shade = static_cast<float>(sc.light.ambient + (1.0 - sc.light.ambient) * lambert);
	if (hit_out) *hit_out = h;
	return albedo * shade;
}

RenderOutput StereoRenderer::render(const mrpt::poses::CPose3D& T_map_cam) const
{
	const int W = p_.width, H = p_.height;
	RenderOutput out;
	out.radiance.create(H, W, CV_32FC3);
	out.depth_z.create(H, W, CV_32FC1);
	out.points_map.create(H, W, CV_32FC3);
	cv::Mat ids(H, W, CV_32SC1);
	const auto R = T_map_cam.getRotationMatrix();
	const Eigen::Vector3d o(T_map_cam.x(), T_map_cam.y(), T_map_cam.z());
	Eigen::Matrix3d Rm;
	for (int i = 0; i < 3; ++i)
		for (int j = 0; j < 3; ++j) Rm(i, j) = R(i, j);
	const double pix = 1.0 / f_px_;
	auto rayDir = [&](double c, double r) { return (Rm * Eigen::Vector3d((c - cx_) / f_px_, (r - cy_) / f_px_, 1.0)).normalized(); };
	const float nan = std::numeric_limits<float>::quiet_NaN();
	parallelFor(H, [&](int r) {
		for (int c = 0; c < W; ++c)
		{
			int id;
			SurfaceHit h;
			const Eigen::Vector3d d = rayDir(c, r);
			const Eigen::Vector3f col = shadeRay(o, d, pix, id, &h);
			out.radiance.at<cv::Vec3f>(r, c) = cv::Vec3f(col.x(), col.y(), col.z());
			ids.at<int>(r, c) = id;
			if (id >= 0)
			{
				out.depth_z.at<float>(r, c) = static_cast<float>(h.t * Eigen::Vector3d(Rm.col(2)).dot(d));
				out.points_map.at<cv::Vec3f>(r, c) = cv::Vec3f(static_cast<float>(h.point.x()), static_cast<float>(h.point.y()), static_cast<float>(h.point.z()));
			}
			else
			{
				out.depth_z.at<float>(r, c) = 0.0f;
				out.points_map.at<cv::Vec3f>(r, c) = cv::Vec3f(nan, nan, nan);
			}
		}
	});
	if (!p_.antialias) return out;
	// Adaptive supersampling: pixels on a geometric edge or a strong contrast step.
	const cv::Mat base = out.radiance.clone();
	static const double off[4][2] = {{-0.375, -0.125}, {0.125, -0.375}, {0.375, 0.125}, {-0.125, 0.375}};
	parallelFor(H, [&](int r) {
		for (int c = 0; c < W; ++c)
		{
			const int id = ids.at<int>(r, c);
			const cv::Vec3f v = base.at<cv::Vec3f>(r, c);
			bool edge = false;
			for (const auto& [dr, dc] : {std::pair{-1, 0}, std::pair{1, 0}, std::pair{0, -1}, std::pair{0, 1}})
			{
				const int rr = r + dr, cc = c + dc;
				if (rr < 0 || cc < 0 || rr >= H || cc >= W) continue;
				const cv::Vec3f w = base.at<cv::Vec3f>(rr, cc);
				if (ids.at<int>(rr, cc) != id || std::abs(w[0] + w[1] + w[2] - v[0] - v[1] - v[2]) > 60.0f) edge = true;
			}
			if (!edge) continue;
			Eigen::Vector3f acc = Eigen::Vector3f::Zero();
			for (const auto& ofs : off)
			{
				int dummy;
				acc += shadeRay(o, rayDir(c + ofs[0], r + ofs[1]), pix, dummy);
			}
			acc *= 0.25f;
			out.radiance.at<cv::Vec3f>(r, c) = cv::Vec3f(acc.x(), acc.y(), acc.z());
		}
	});
	return out;
}

namespace
{
inline uint64_t splitmix(uint64_t& s)
{
	uint64_t z = (s += 0x9e3779b97f4a7c15ull);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
	return z ^ (z >> 31);
}
/** 4096 standard-normal samples (Box-Muller, fixed seed): noise by table look-up, ~20x cheaper
 * than evaluating log/cos per pixel and channel. */
const std::array<float, 4096>& gaussTable()
{
	static const std::array<float, 4096> table = [] {
		std::array<float, 4096> t{};
		uint64_t s = 12345;
		for (auto& v : t)
		{
			const uint64_t bits = splitmix(s);
			const double u1 = ((bits >> 32) + 1.0) / 4294967297.0, u2 = (bits & 0xffffffffu) / 4294967296.0;
			v = static_cast<float>(std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * M_PI * u2));
		}
		return t;
	}();
	return table;
}
}  // namespace

cv::Mat StereoRenderer::develop(const cv::Mat& radiance, double gain, double bias, uint64_t noise_seed) const
{
	cv::Mat out(radiance.rows, radiance.cols, CV_8UC3);
	const float sigma = static_cast<float>(p_.noise_sigma);
	const auto& table = gaussTable();
	parallelFor(radiance.rows, [&](int r) {
		uint64_t s = noise_seed * 0x100000001b3ull + static_cast<uint64_t>(r);
		for (int c = 0; c < radiance.cols; ++c)
		{
			const cv::Vec3f v = radiance.at<cv::Vec3f>(r, c);
			cv::Vec3b& o = out.at<cv::Vec3b>(r, c);
			const uint64_t bits = splitmix(s);
			for (int k = 0; k < 3; ++k)
			{
				const float x = static_cast<float>(v[k] * gain + bias) + sigma * table[(bits >> (12 * k)) & 4095] + 0.5f;
				o[2 - k] = static_cast<uint8_t>(std::clamp(x, 0.0f, 255.0f));	// RGB -> BGR, rounded
			}
		}
	});
	return out;
}
}  // namespace lsm::sim
