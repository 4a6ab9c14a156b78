# Third-party dependencies, found once for all modules (Debian 12 packages; scripts/setup
# installs them). Every one is required: a missing package stops the configure with
# CMake's message naming it, never a silently missing feature.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d objdetect freetype)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(ZLIB 1.2.9 REQUIRED)  # crc32_z (splintr/bytes.h)
find_package(Boost 1.74 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)  # the core's logistic fit of ridge weights
pkg_check_modules(FLANN REQUIRED IMPORTED_TARGET flann)
pkg_check_modules(TESSERACT REQUIRED IMPORTED_TARGET tesseract lept)

# Simulator side (sim/*).
find_package(Bullet REQUIRED)         # plain module mode: its CONFIG mode is broken
find_package(glm REQUIRED)
find_package(assimp REQUIRED)
find_package(TinyGLTF REQUIRED)
pkg_check_modules(MINIZIP REQUIRED IMPORTED_TARGET minizip)  # sweethome3d-furniture's .sh3f zips
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
