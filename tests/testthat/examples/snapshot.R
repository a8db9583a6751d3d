# The examples of rgl 1.0.1's help page snapshot.Rd, unchanged (GPL, by rgl's
# authors), run by test-rgl-examples.R. Extracted by tools/rgl-examples.R.


if (interactive() && !in_pkgdown_example()) {
  saveopts <- options(rgl.useNULL = TRUE)
  plot3d(matrix(rnorm(300), ncol = 3, dimnames = list(NULL, c("x", "y", "z"))), 
         col = "red")
  options(saveopts)
  browseURL(snapshot3d())
}

## Not run: 
##D 
##D #
##D # create animation
##D #
##D 
##D shade3d(oh3d(), color = "red")
##D rgl.bringtotop()
##D view3d(0, 20)
##D 
##D olddir <- setwd(tempdir())
##D for (i in 1:45) {
##D   view3d(i, 20)
##D   filename <- paste("pic", formatC(i, digits = 1, flag = "0"), ".png", sep = "")
##D   snapshot3d(filename)
##D }
##D ## Now run ImageMagick in tempdir().  Use 'convert' instead of 'magick'
##D ## if you have an older version of ImageMagick:
##D ##    magick -delay 10 *.png -loop 0 pic.gif
##D setwd(olddir)
## End(Not run)




