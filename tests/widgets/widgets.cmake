# Widget tests (Qt Test, offscreen)
