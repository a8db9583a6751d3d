# The examples of rgl 1.0.1's help page observer3d.Rd, unchanged (GPL, by rgl's
# authors), run by test-rgl-examples.R. Extracted by tools/rgl-examples.R.


example(surface3d)  # The volcano data
observer3d(0, 0, 440) # Viewed from very close up



