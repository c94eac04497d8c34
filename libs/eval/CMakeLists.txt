lsm_add_library(eval
  SOURCES
    src/register.cpp
    src/CellConfusion.cpp
    src/CellMetrics.cpp
    src/PaperStyleMetrics.cpp
    src/CellEvaluation.cpp
    src/CellReport.cpp
    src/CellReport_text.cpp
    src/CellReport_json.cpp
    src/CellsCommand.cpp
    src/DisparityEvaluation.cpp
    src/DisparityEvaluation_io.cpp
    src/DisparityCommand.cpp
    src/DisparityCommand_report.cpp
    src/SafetyFigure.cpp
    src/FigureCommand.cpp
    src/EvalApp.cpp
  PUBLIC_DEPS lsm::core opencv_core
  PRIVATE_DEPS nlohmann_json::nlohmann_json lsm::tclap lsm::stereo opencv_imgcodecs opencv_imgproc)
target_compile_definitions(lsm_eval PRIVATE LSM_VERSION="${PROJECT_VERSION}")
