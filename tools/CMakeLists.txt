add_subdirectory(deroa)
