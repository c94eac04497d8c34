#pragma once
/** @file register.h  Class registration of libs/safety (no serializable classes; kept for symmetry). */
namespace lsm
{
void registerAllClasses_lsm_safety();
}
