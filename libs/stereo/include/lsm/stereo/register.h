#pragma once
/** @file register.h  Class registration of libs/stereo (DESIGN §6). */
namespace lsm
{
/** Registers the MRPT-serializable classes of lsm_stereo (none yet; kept so every lib has one). */
void registerAllClasses_lsm_stereo();
}  // namespace lsm
