#pragma once
/** @file register.h  Registration of libs/live: the CRawlogReplaySensor driver (CGenericSensor registry). */
namespace lsm
{
void registerAllClasses_lsm_live();
}
