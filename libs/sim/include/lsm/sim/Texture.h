#pragma once
/** @file Texture.h
 * Surface appearance for lsm-sim: procedural textures (concrete, asphalt, paving tiles, grass,
 * wood, painted wall, flat) with realistically low contrast, or a tiled image file.
 *
 * Procedural textures are band-limited: octaves finer than the pixel footprint are faded out, the
 * texture-space counterpart of anti-aliasing, so distant or grazing surfaces do not alias.
 * Thread-safe for concurrent evaluate() calls once constructed.
 */
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace cv
{
class Mat;
}

namespace lsm::sim
{
enum class TextureType
{
	Flat,
	Concrete,
	Asphalt,
	Tiles,
	Grass,
	Wood,
	Wall,
	Image
};

struct TextureSpec
{
	TextureType type = TextureType::Concrete;
	Eigen::Vector3f colour_rgb{150, 150, 150};	//!< mean colour, 0..255
	float contrast = 1.0f;	//!< multiplies every variation amplitude (0 = flat)
	float scale_m = 0.3f;  //!< tile size (tiles), plank width (wood), image size (image) [m]
	std::string file;  //!< image file (type image)
	uint32_t seed = 0;	//!< noise seed offset, so two concrete surfaces differ
};

/** Parses a preset name ("concrete", "asphalt", "tiles", "grass", "wood", "wall", "flat");
 * false for an unknown name. Fills the preset's colour and scale. */
bool textureFromPreset(const std::string& name, TextureSpec& out);

class Texture
{
   public:
	/** Throws std::runtime_error naming the file if an image texture cannot be read. */
	explicit Texture(const TextureSpec& spec);
	~Texture();
	Texture(Texture&&) noexcept;
	Texture& operator=(Texture&&) noexcept;

	/** RGB (0..255, unclamped) at texture coordinates (u, v) [m], for a pixel footprint of
	 * `footprint_m` metres on the surface. */
	Eigen::Vector3f evaluate(double u, double v, double footprint_m) const;

	const TextureSpec& spec() const { return spec_; }

   private:
	float procedural(double u, double v, double fp) const;
	Eigen::Vector3f sampleImage(double u, double v, double fp) const;
	TextureSpec spec_;
	std::vector<std::shared_ptr<cv::Mat>> pyramid_;	 //!< image texture mip levels (float RGB)
};

/** Smooth value noise in [-1, 1], deterministic in (x, y, seed). */
float valueNoise(double x, double y, uint32_t seed);
/** Band-limited fractal noise: octaves from `base_wavelength_m` down, each halved, stopping where
 * the wavelength falls below twice the footprint (with a smooth fade). Roughly in [-1, 1]. */
float fbm(double x, double y, double base_wavelength_m, int octaves, double footprint_m, uint32_t seed);

}  // namespace lsm::sim
