#include "lsm/core/Labels.h"

#include <algorithm>
#include <cctype>

namespace lsm
{
const char* labelName(Label l)
{
	switch (l)
	{
		case Label::Unknown: return "UNKNOWN";
		case Label::Ground: return "GROUND";
		case Label::AboveGround: return "ABOVE_GROUND";
		case Label::BelowGround: return "BELOW_GROUND";
		case Label::DropOffEdge: return "DROP_OFF_EDGE";
	}
	return "INVALID";
}

std::optional<Label> labelFromCode(int c)
{
	if (c < 0 || c >= kNumLabels) return std::nullopt;
	return static_cast<Label>(c);
}

std::optional<Label> labelFromName(const std::string& name)
{
	std::string up = name;
	std::transform(up.begin(), up.end(), up.begin(), [](unsigned char ch) { return std::toupper(ch); });
	for (int c = 0; c < kNumLabels; ++c)
		if (up == labelName(static_cast<Label>(c))) return static_cast<Label>(c);
	return std::nullopt;
}

Rgb labelColour(Label l)
{
	switch (l)
	{
		case Label::Unknown: return {200, 200, 200};
		case Label::Ground: return {255, 255, 255};
		case Label::AboveGround: return {0, 0, 0};
		case Label::BelowGround: return {70, 70, 70};
		case Label::DropOffEdge: return {135, 135, 135};
	}
	return {255, 0, 255};
}
}  // namespace lsm
