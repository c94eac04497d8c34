// lsm-eval: safety maps (and later disparity images) vs ground truth. Logic: lsm::eval::EvalApp.

#include <iostream>

#include "lsm/core/ErrorText.h"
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
		std::cerr << "lsm-eval: error: " << lsm::errorText(e) << std::endl;
		return 1;
	}
}
