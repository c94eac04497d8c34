#pragma once
/** @file register.h  Class registration of libs/eval (DESIGN §6). */
namespace lsm
{
/** Registers the MRPT-serializable classes of lsm_eval (none yet; kept so every lib has one). */
void registerAllClasses_lsm_eval();
}  // namespace lsm
