#pragma once
/** @file register.h  Class registration of libs/core (DESIGN §6). */
namespace lsm
{
/** Registers the MRPT-serializable classes of lsm_core (none yet; kept so every lib has one). */
void registerAllClasses_lsm_core();
}  // namespace lsm
