#pragma once
/** @file register.h  Class registration of libs/pose (DESIGN §6). */
namespace lsm
{
/** Touches the MRPT classes lsm_pose reads (scans, odometry, actions, the maps CMultiMetricMap
 * creates from the .ini), so mrpt-obs, mrpt-maps and mrpt-slam stay linked and registered. */
void registerAllClasses_lsm_pose();
}  // namespace lsm
