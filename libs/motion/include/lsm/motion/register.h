#pragma once
/** @file register.h  Class registration of libs/motion (DESIGN §6). */
namespace lsm
{
/** libs/motion has no MRPT-serializable classes (the motion grid lives in libs/maps); kept so that
 * every library has the same entry point. */
void registerAllClasses_lsm_motion();
}  // namespace lsm
