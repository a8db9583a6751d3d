# The examples of rgl 1.0.1's help page subdivision3d.Rd, unchanged (GPL, by rgl's
# authors), run by test-rgl-examples.R. Extracted by tools/rgl-examples.R.
###   normalize.mesh3d deform.mesh3d


  open3d()
  shade3d( subdivision3d( cube3d(), depth = 3 ), color = "red", alpha = 0.5 )



