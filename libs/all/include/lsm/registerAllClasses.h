#pragma once
/** @file registerAllClasses.h
 * lsm::registerAllClasses(): every app and test main calls it first, so the MRPT class registry
 * holds every lsm class even when the linker would otherwise drop a library (DESIGN §6).
 */
#include "lsm/core/register.h"
#include "lsm/eval/register.h"
#include "lsm/maps/register.h"
#include "lsm/motion/register.h"
#include "lsm/safety/register.h"
#include "lsm/sim/register.h"
#include "lsm/stereo/register.h"
#include "lsm/pose/register.h"
#include "lsm/pipeline/register.h"

namespace lsm
{
inline void registerAllClasses()
{
	registerAllClasses_lsm_core();
	registerAllClasses_lsm_sim();
	registerAllClasses_lsm_stereo();
	registerAllClasses_lsm_pose();
	registerAllClasses_lsm_pipeline();
	registerAllClasses_lsm_eval();
	registerAllClasses_lsm_maps();
	registerAllClasses_lsm_motion();
	registerAllClasses_lsm_safety();
}
}  // namespace lsm
