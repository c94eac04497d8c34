// parseFrameRange (--frames A:B): the accepted forms by hand, and every malformed one rejected
// with a message naming the flag and the text.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "lsm/pipeline/BuildApp.h"

namespace lsm::pipeline
{
namespace
{
struct Range
{
	int first, last;
};

Range parse(const std::string& text)
{
	Range r{-99, -99};
	parseFrameRange(text, r.first, r.last);
	return r;
}
}  // namespace

TEST(FrameRange, BothEnds)
{
	const Range r = parse("0:100");
	EXPECT_EQ(r.first, 0);
	EXPECT_EQ(r.last, 100);
	const Range s = parse("5:15");
	EXPECT_EQ(s.first, 5);
	EXPECT_EQ(s.last, 15);
}

TEST(FrameRange, OpenEndRunsToTheEnd)
{
	const Range r = parse("50:");
	EXPECT_EQ(r.first, 50);
	EXPECT_EQ(r.last, -1);	// -1 = to the end
}

TEST(FrameRange, OpenStartBeginsAtFrameZero)
{
	const Range r = parse(":200");
	EXPECT_EQ(r.first, 0);
	EXPECT_EQ(r.last, 200);
}

TEST(FrameRange, BothOpenIsEverything)
{
	const Range r = parse(":");
	EXPECT_EQ(r.first, 0);
	EXPECT_EQ(r.last, -1);
}

TEST(FrameRange, MalformedFormsThrowNamingTheFlag)
{
	for (const std::string bad : {"a:b", "5", "10:5", "5:5", "-3:10", "1:2:3", "3.5:9", "", "7:x"})
	{
		SCOPED_TRACE("'" + bad + "'");
		int first = 42, last = 43;
		try
		{
			parseFrameRange(bad, first, last);
			ADD_FAILURE() << "accepted";
		}
		catch (const std::invalid_argument& e)
		{
			const std::string what = e.what();
			EXPECT_NE(what.find("--frames"), std::string::npos) << what;
			EXPECT_NE(what.find("'" + bad + "'"), std::string::npos) << what;
		}
	}
}

}  // namespace lsm::pipeline
