#pragma once
/** @file Labels.h
 * The five safety-map labels (DESIGN §4). The numeric codes are the pixel values of every
 * `labels.png` lsm writes or reads, and the `labels` legend of `safety_map.yaml`.
 */
#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace lsm
{
/** Label code of one safety-map cell. Unsafe = AboveGround, BelowGround, DropOffEdge. */
enum class Label : uint8_t
{
	Unknown = 0,  //!< no evidence (avoided by a planner, but not a detection)
	Ground = 1,	 //!< reachable level ground or traversable incline (safe)
	AboveGround = 2,  //!< obstacle or overhang
	BelowGround = 3,  //!< unreachable surface below the neighbouring ground
	DropOffEdge = 4	 //!< reachable ground along the lip of a drop
};

constexpr int kNumLabels = 5;

struct Rgb
{
	uint8_t r = 0, g = 0, b = 0;
};

/** Upper-case name, e.g. "DROP_OFF_EDGE". */
const char* labelName(Label l);
/** Parses a code 0..4; std::nullopt for anything else. */
std::optional<Label> labelFromCode(int code);
/** Parses a name as printed by labelName() (case-insensitive). */
std::optional<Label> labelFromName(const std::string& name);
/** The 2008 paper's Fig. 5 colours: white ground, black above ground, dark grey below ground,
 * intermediate grey drop-off edge, light grey unknown. */
Rgb labelColour(Label l);
/** True for the hazard labels 2, 3, 4. */
constexpr bool isUnsafe(Label l)
{
	return l == Label::AboveGround || l == Label::BelowGround || l == Label::DropOffEdge;
}
constexpr uint8_t code(Label l) { return static_cast<uint8_t>(l); }

}  // namespace lsm
