// lsm-eval: safety maps (and later disparity images) vs ground truth. Logic: lsm::eval::EvalApp.
#include <mrpt/core/exceptions.h>

#include <iostream>

#include "lsm/eval/EvalApp.h"
#include "lsm/registerAllClasses.h"

int main(int argc, char** argv)
{
	try
	{
		lsm::registerAllClasses();
		lsm::eval::EvalApp app;
		if (!app.initialize(argc, argv)) return 0;	// --help / --version
		app.run();
		return 0;
	}
	catch (const std::exception& e)
	{
		std::cerr << "lsm-eval: error: " << mrpt::exception_to_str(e) << std::endl;
		return 1;
	}
}
