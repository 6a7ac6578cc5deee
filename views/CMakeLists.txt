# Workbench panels and 3D views (issues 6 and 8): Qt on top of the kernel.
