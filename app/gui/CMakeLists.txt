# The leme workbench executable (issue 6).
