# Steering widgets (issue 7): a Qt library that does not include the kernel.
