#pragma once
/** @file register.h  Class registration of libs/importer (none of its own; kept for symmetry). */
namespace lsm
{
void registerAllClasses_lsm_importer();
}
