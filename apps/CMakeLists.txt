add_subdirectory(lgmd)
