# The examples of rgl 1.0.1's help page viewpoint.Rd, unchanged (GPL, by rgl's
# authors), run by test-rgl-examples.R. Extracted by tools/rgl-examples.R.


## Not run: 
##D # animated round trip tour for 10 seconds
##D 
##D open3d()
##D shade3d(oh3d(), color = "red")
##D 
##D start <- proc.time()[3]
##D while ((i <- 36*(proc.time()[3] - start)) < 360) {
##D   view3d(i, i/4); 
##D }
## End(Not run)



