// GoogleTest main of every lsm test binary: registers all lsm classes first (DESIGN §6).
#include <gtest/gtest.h>

#include "lsm/registerAllClasses.h"

int main(int argc, char** argv)
{
	lsm::registerAllClasses();
	::testing::InitGoogleTest(&argc, argv);
	return RUN_ALL_TESTS();
}
