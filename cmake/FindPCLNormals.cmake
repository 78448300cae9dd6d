# Finds the part of PCL that the normals reference needs (common, features and the search and kdtree libraries that features links), without PCLConfig.cmake:
# on Debian 12 that file loads VTK, whose CMake package asks for MPI targets that a build without MPI
# does not have. Defines the imported target PCLNormals::PCLNormals.
find_path(PCLNormals_INCLUDE_DIR pcl/features/integral_image_normal.h PATH_SUFFIXES pcl-1.13 pcl-1.12 pcl-1.11)
find_library(PCLNormals_COMMON_LIBRARY pcl_common)
find_library(PCLNormals_FEATURES_LIBRARY pcl_features)
find_library(PCLNormals_SEARCH_LIBRARY pcl_search)
find_library(PCLNormals_KDTREE_LIBRARY pcl_kdtree)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(PCLNormals
  REQUIRED_VARS PCLNormals_INCLUDE_DIR PCLNormals_COMMON_LIBRARY PCLNormals_FEATURES_LIBRARY
                PCLNormals_SEARCH_LIBRARY PCLNormals_KDTREE_LIBRARY)
if(PCLNormals_FOUND AND NOT TARGET PCLNormals::PCLNormals)
  add_library(PCLNormals::PCLNormals INTERFACE IMPORTED)
  set_target_properties(PCLNormals::PCLNormals PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${PCLNormals_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${PCLNormals_FEATURES_LIBRARY};${PCLNormals_SEARCH_LIBRARY};${PCLNormals_KDTREE_LIBRARY};${PCLNormals_COMMON_LIBRARY};Eigen3::Eigen")
endif()
