# GUI tests (Qt Test, under xvfb-run)
