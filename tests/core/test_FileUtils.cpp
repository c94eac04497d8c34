// FileUtils: where an app finds its shipped default files when the source tree has moved.
#include <gtest/gtest.h>

#include <filesystem>

#include "TempDirTest.h"
#include "lsm/core/FileUtils.h"

namespace lsm
{
namespace fs = std::filesystem;

class ShippedFile : public test::TempDirTest
{
};

TEST_F(ShippedFile, CompiledPathFirstThenBesideTheBuildFolderThenShare)
{
	const std::string compiled = path("old_tree/config/build-cs.ini");	 // not there: the tree moved
	const std::string exe = writeText("tree/build/bin/lsm-build", "");	// stands for the binary
	writeText("prefix/bin/lsm-build", "");
	EXPECT_EQ(shippedFile(compiled, "config/build-cs.ini", exe), compiled);	 // nothing found: the compiled path, for the error
	writeText("prefix/share/lsm/config/build-cs.ini", "[build]\n");
	EXPECT_EQ(shippedFile(compiled, "config/build-cs.ini", path("prefix/bin/lsm-build")), fs::weakly_canonical(path("prefix/share/lsm/config/build-cs.ini")).string());
	writeText("tree/config/build-cs.ini", "[build]\n");
	EXPECT_EQ(shippedFile(compiled, "config/build-cs.ini", exe), fs::weakly_canonical(path("tree/config/build-cs.ini")).string());
	writeText("old_tree/config/build-cs.ini", "[build]\n");
	EXPECT_EQ(shippedFile(compiled, "config/build-cs.ini", exe), compiled);	 // the compiled path wins when it exists
}
}  // namespace lsm
