# bgplot3d(): a base-graphics plot drawn with png() as the flat background.
spheres3d(0, 0, 0, radius = 1, color = "orange")
bgplot3d({
  plot(1:10, (1:10)^2, pch = 19, col = "darkgreen", main = "squares")
  abline(h = 50, col = "grey")
})
