# Tests of lgmd_io (added with io/).
