lsm_add_app(lsm-eval SOURCES main.cpp DEPS lsm::all)
