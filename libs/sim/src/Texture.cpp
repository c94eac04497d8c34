#include "lsm/sim/Texture.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace lsm::sim
{
namespace
{
inline uint32_t hash3(int32_t x, int32_t y, uint32_t s)
{
	uint32_t h = static_cast<uint32_t>(x) * 0x8da6b343u ^ static_cast<uint32_t>(y) * 0xd8163841u ^ s * 0xcb1ab31fu;
	h ^= h >> 13;
	h *= 0x5bd1e995u;
	h ^= h >> 15;
	return h;
}
inline float hashUnit(int32_t x, int32_t y, uint32_t s) { return (hash3(x, y, s) & 0xffffff) / 8388607.5f - 1.0f; }
inline float smooth(float t) { return t * t * (3 - 2 * t); }
/** Weight of an octave of wavelength w for a footprint fp: 1 when w >= 4 fp, 0 when w <= 2 fp. */
inline float bandWeight(double w, double fp)
{
	const double r = w / std::max(fp, 1e-9);
	return r >= 4 ? 1.0f : r <= 2 ? 0.0f : static_cast<float>((r - 2) / 2);
}
}  // namespace

float valueNoise(double x, double y, uint32_t seed)
{
	const double fx = std::floor(x), fy = std::floor(y);
	const int32_t ix = static_cast<int32_t>(fx), iy = static_cast<int32_t>(fy);
	const float tx = smooth(static_cast<float>(x - fx)), ty = smooth(static_cast<float>(y - fy));
	const float a = hashUnit(ix, iy, seed), b = hashUnit(ix + 1, iy, seed);
	const float c = hashUnit(ix, iy + 1, seed), d = hashUnit(ix + 1, iy + 1, seed);
	return (a + (b - a) * tx) + ((c + (d - c) * tx) - (a + (b - a) * tx)) * ty;
}

float fbm(double x, double y, double w, int octaves, double fp, uint32_t seed)
{
	float sum = 0, amp = 1, norm = 0;
	for (int o = 0; o < octaves; ++o, w *= 0.5, amp *= 0.6f)
	{
		norm += amp;
		const float bw = bandWeight(w, fp);
		if (bw <= 0) break;
		sum += amp * bw * valueNoise(x / w, y / w, seed + 101u * o);
	}
	return norm > 0 ? sum / norm * 1.6f : 0.0f;
}

bool textureFromPreset(const std::string& name, TextureSpec& t)
{
	struct Preset
	{
		const char* name;
		TextureType type;
		Eigen::Vector3f rgb;
		float scale;
	};
	static const Preset presets[] = {
		{"flat", TextureType::Flat, {160, 160, 160}, 1.0f},		  {"concrete", TextureType::Concrete, {158, 155, 148}, 1.0f},
		{"asphalt", TextureType::Asphalt, {82, 82, 86}, 1.0f},	  {"tiles", TextureType::Tiles, {170, 150, 135}, 0.3f},
		{"grass", TextureType::Grass, {78, 112, 52}, 1.0f},		  {"wood", TextureType::Wood, {150, 108, 68}, 0.12f},
		{"wall", TextureType::Wall, {214, 208, 196}, 1.0f},		  {"image", TextureType::Image, {128, 128, 128}, 1.0f},
	};
	for (const auto& p : presets)
		if (name == p.name)
		{
			t.type = p.type;
			t.colour_rgb = p.rgb;
			t.scale_m = p.scale;
			return true;
		}
	return false;
}

Texture::Texture(const TextureSpec& spec) : spec_(spec)
{
	if (spec_.type != TextureType::Image) return;
	cv::Mat img = cv::imread(spec_.file, cv::IMREAD_COLOR);
	if (img.empty()) throw std::runtime_error("cannot read texture image '" + spec_.file + "'");
	cv::Mat f;
	img.convertTo(f, CV_32FC3);
	pyramid_.push_back(std::make_shared<cv::Mat>(f));
	while (pyramid_.back()->cols > 4 && pyramid_.back()->rows > 4)
	{
		auto next = std::make_shared<cv::Mat>();
		cv::pyrDown(*pyramid_.back(), *next);
		pyramid_.push_back(next);
	}
}
Texture::~Texture() = default;
Texture::Texture(Texture&&) noexcept = default;
Texture& Texture::operator=(Texture&&) noexcept = default;

float Texture::procedural(double u, double v, double fp) const
{
	const uint32_t s = spec_.seed * 7919u + static_cast<uint32_t>(spec_.type) * 31u;
	switch (spec_.type)
	{
		case TextureType::Flat: return 0.0f;
		case TextureType::Concrete:
			// Low-contrast mottling, mid-scale stains and aggregate (1-12 cm), fine grain.
			return 0.04f * fbm(u, v, 0.8, 3, fp, s) + 0.09f * fbm(u, v, 0.12, 4, fp, s + 7) + 0.05f * fbm(u, v, 0.012, 2, fp, s + 13);
		case TextureType::Asphalt:
		{
			float g = 0.12f * fbm(u, v, 0.012, 3, fp, s + 3) + 0.06f * fbm(u, v, 0.08, 3, fp, s + 5) + 0.04f * fbm(u, v, 1.0, 3, fp, s);
			if (bandWeight(0.01, fp) > 0 && hashUnit(static_cast<int32_t>(std::floor(u / 0.006)), static_cast<int32_t>(std::floor(v / 0.006)), s + 9) > 0.93f)
				g += 0.25f * bandWeight(0.01, fp);	// light aggregate stones
			return g;
		}
		case TextureType::Tiles:
		{
			const double ts = spec_.scale_m;
			const double fu = u / ts - std::floor(u / ts), fv = v / ts - std::floor(v / ts);
			const double grout = 0.012 / ts;
			const float tile = 0.05f * hashUnit(static_cast<int32_t>(std::floor(u / ts)), static_cast<int32_t>(std::floor(v / ts)), s);
			const float line = (fu < grout || fv < grout) ? -0.25f * bandWeight(0.024, fp) : 0.0f;
			return tile + line + 0.06f * fbm(u, v, 0.1, 4, fp, s + 5);
		}
		case TextureType::Grass: return 0.22f * fbm(u, v, 0.03, 3, fp, s) + 0.10f * fbm(u, v, 0.4, 3, fp, s + 11);
		case TextureType::Wood:
		{
			const double plank = std::floor(v / spec_.scale_m);
			const float grain = static_cast<float>(std::sin(2 * M_PI * (v * 25 + 2.0 * valueNoise(u * 1.5, v * 4, s))));
			return 0.08f * grain * bandWeight(0.04, fp) + 0.06f * hashUnit(static_cast<int32_t>(plank), 0, s + 1) +
				0.03f * fbm(u, v, 0.05, 2, fp, s + 2);
		}
		case TextureType::Wall: return 0.015f * fbm(u, v, 0.5, 3, fp, s) + 0.02f * fbm(u, v, 0.15, 4, fp, s + 4);
		case TextureType::Image: return 0.0f;
	}
	return 0.0f;
}

Eigen::Vector3f Texture::sampleImage(double u, double v, double fp) const
{
	const cv::Mat& base = *pyramid_.front();
	const double texel_m = spec_.scale_m / base.cols;
	const int level = std::clamp(static_cast<int>(std::floor(std::log2(std::max(1.0, fp / texel_m)))), 0,
								 static_cast<int>(pyramid_.size()) - 1);
	const cv::Mat& img = *pyramid_[level];
	const double px = (u / spec_.scale_m - std::floor(u / spec_.scale_m)) * img.cols;
	const double py = (1.0 - (v / spec_.scale_m - std::floor(v / spec_.scale_m))) * img.rows;
	const int x0 = static_cast<int>(std::floor(px)), y0 = static_cast<int>(std::floor(py));
	const float ax = static_cast<float>(px - x0), ay = static_cast<float>(py - y0);
	auto at = [&](int x, int y) {
		const auto& p = img.at<cv::Vec3f>((y % img.rows + img.rows) % img.rows, (x % img.cols + img.cols) % img.cols);
		return Eigen::Vector3f(p[2], p[1], p[0]);
	};
	return (at(x0, y0) * (1 - ax) + at(x0 + 1, y0) * ax) * (1 - ay) + (at(x0, y0 + 1) * (1 - ax) + at(x0 + 1, y0 + 1) * ax) * ay;
}

Eigen::Vector3f Texture::evaluate(double u, double v, double fp) const
{
	if (spec_.type == TextureType::Image) return sampleImage(u, v, fp);
	const float k = 1.0f + spec_.contrast * procedural(u, v, fp);
	return spec_.colour_rgb * k;
}
}  // namespace lsm::sim
