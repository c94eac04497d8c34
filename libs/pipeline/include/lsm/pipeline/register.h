#pragma once
/** @file register.h  Class registration of libs/pipeline (none of its own; kept for symmetry). */
namespace lsm
{
void registerAllClasses_lsm_pipeline();
}
