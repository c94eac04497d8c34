#pragma once
/** @file register.h  Class registration of libs/sim (DESIGN §6). */
namespace lsm
{
/** Registers the MRPT classes lsm_sim serializes (the observation classes it writes). */
void registerAllClasses_lsm_sim();
}  // namespace lsm
