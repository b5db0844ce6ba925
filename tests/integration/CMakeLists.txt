sf_add_subdirectories(.)
