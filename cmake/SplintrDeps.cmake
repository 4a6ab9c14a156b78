# Third-party dependencies, found once for all modules (Debian 12 packages).
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d objdetect freetype)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 QUIET)
find_package(SQLite3 REQUIRED)
find_package(Boost 1.74 REQUIRED)
pkg_check_modules(FLANN REQUIRED IMPORTED_TARGET flann)
pkg_check_modules(TESSERACT REQUIRED IMPORTED_TARGET tesseract lept)

# Simulator-side dependencies (sim/*).
find_package(Bullet QUIET)            # plain module mode: its CONFIG mode is broken
find_package(Eigen3 QUIET NO_MODULE)
find_package(glm QUIET)
find_package(assimp QUIET)
find_package(TinyGLTF QUIET)
pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
