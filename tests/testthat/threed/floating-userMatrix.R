# decorate3d()'s labels after a turn by the user matrix (the way the mouse turns it).
set.seed(3)
x <- rnorm(12)
y <- rnorm(12)
z <- rnorm(12)
plot3d(x, y, z, col = "red", size = 5, main = "title", sub = "sub")
par3d(userMatrix = rotationMatrix(pi / 2, 0, 0, 1) %*% par3d("userMatrix"))
