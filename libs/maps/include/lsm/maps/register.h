#pragma once
/** @file register.h  Class registration of libs/maps (DESIGN §6). */
namespace lsm
{
/** Registers CLogOddsVoxelMap and CSafetyGridMap with MRPT's class registry (serialization and
 * CMultiMetricMap .ini creation). */
void registerAllClasses_lsm_maps();
}  // namespace lsm
