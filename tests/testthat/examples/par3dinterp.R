# The examples of rgl 1.0.1's help page par3dinterp.Rd, unchanged (GPL, by rgl's
# authors), run by test-rgl-examples.R. Extracted by tools/rgl-examples.R.


f <- par3dinterp( zoom = c(1, 2, 3, 1) )
f(0)
f(1)
f(0.5)
## Not run: 
##D play3d(f)
## End(Not run)



