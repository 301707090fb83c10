# cmake --install build --prefix P: the binaries and the jamcampaign-mpirun launcher in P/bin, the
# campaigns, the Slurm script and the Python reader in P/share/jamcampaign/{campaigns,slurm,python},
# and the engine as a CMake package, so that a site builds a
# module against it with find_package(jamcampaign) and target_link_libraries(... jam::core).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS jamcampaign jamanalyze jambench jamjob RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS ${PROJECT_SOURCE_DIR}/campaign/jamcampaign-mpirun
        DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/campaigns/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/jamcampaign/campaigns)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/slurm/ DESTINATION ${CMAKE_INSTALL_DATADIR}/jamcampaign/slurm
        USE_SOURCE_PERMISSIONS)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/python/ DESTINATION ${CMAKE_INSTALL_DATADIR}/jamcampaign/python
        PATTERN "__pycache__" EXCLUDE)

install(TARGETS jam_core EXPORT jamcampaignTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/jamcampaign
        FILES_MATCHING PATTERN "*.hpp")
set(package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/jamcampaign)
install(EXPORT jamcampaignTargets NAMESPACE jam:: DESTINATION ${package_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/jamcampaignConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/jamcampaignConfig.cmake
                              INSTALL_DESTINATION ${package_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/jamcampaignConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/jamcampaignConfig.cmake
              ${PROJECT_BINARY_DIR}/jamcampaignConfigVersion.cmake
        DESTINATION ${package_dir})
