# A unit cube of quads in six colours, seen with rgl's starting user matrix.
cube <- rbind(
  c(0, 0, 0), c(1, 0, 0), c(1, 1, 0), c(0, 1, 0),  # z = 0
  c(0, 0, 1), c(1, 0, 1), c(1, 1, 1), c(0, 1, 1))  # z = 1
faces <- c(1, 4, 3, 2,  5, 6, 7, 8,  1, 2, 6, 5,  2, 3, 7, 6,  3, 4, 8, 7,  4, 1, 5, 8)
cols <- rep(c("red", "green", "blue", "yellow", "cyan", "magenta"), each = 4)
quads3d(cube[faces, 1], cube[faces, 2], cube[faces, 3], color = cols)
