#pragma once
// Private: scene-object builders (one function per object type), used by the scene loader.
#include <functional>
#include <string>

#include "lsm/core/YamlHelpers.h"
#include "lsm/sim/Scene.h"

namespace lsm::sim::detail
{
struct BuildContext
{
	Scene& scene;
	/** Material for key `key` of `obj` (a preset name, a name from `textures:`, or a map);
	 * `fallback` preset when the key is absent. */
	std::function<int(const YamlNode& obj, const std::string& key, const std::string& fallback)> material;
};

/** Adds the solids of one entry of `objects:`; throws naming the key on bad values. */
void addSceneObject(const YamlNode& obj, BuildContext& ctx);

/** Names of all object types, for error messages and docs. */
const char* objectTypeList();

}  // namespace lsm::sim::detail
