# End-to-end tests of the lgmd CLI (added with apps/).
