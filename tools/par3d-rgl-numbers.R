# The numbers tests/testthat/test-par3d.R compares with: rgl 1.0.1's par3d() matrices,
# observer, viewports, rgl.user2window() and snapshot sizes for the tests' scenes.
# Runs rgl (never rglvtk) in its own process:
#   xvfb-run -a Rscript tools/par3d-rgl-numbers.R
options(rgl.useNULL=FALSE); library(rgl)
open3d(); par3d(windowRect=c(0,0,256,256))
points3d(c(0,1,2), c(0,2,1), c(0,1,3))
cat("bbox0:", par3d("bbox"), "\n")
r <- try(par3d(bbox = c(0,10,0,10,0,10)), silent=TRUE); cat("setbbox:", if (inherits(r,"try-error")) paste("ERR", r) else "ok", "\n")
cat("bbox1:", par3d("bbox"), "\n")
dput(list(model = par3d("modelMatrix"), proj = par3d("projMatrix"), observer = par3d("observer"), viewport = par3d("viewport"), u2w = rgl.user2window(c(0,1,2), c(0,2,1), c(0,1,3))))
par3d(ignoreExtent = TRUE); points3d(10, 10, 10); par3d(ignoreExtent = FALSE)
cat("bbox2:", par3d("bbox"), "\n")
par3d(windowRect = c(0, 0, 300, 200))
cat("wr:", par3d("windowRect"), " vp:", par3d("viewport"), "\n")
dput(list(proj2 = par3d("projMatrix"), model2=par3d("modelMatrix")))
observer3d(0.5, 0.2, 8)
dput(list(obs = par3d("observer"), model3 = par3d("modelMatrix"), proj3 = par3d("projMatrix")))
p <- observer3d(auto = TRUE); cat("prev:", p, " now:", par3d("observer"), "\n")
view3d(theta=30, phi=20, fov=45, zoom=0.7)
dput(list(model4 = par3d("modelMatrix"), proj4 = par3d("projMatrix"), obs4=par3d("observer")))
# subscene
r <- try(par3d(observer=c(1,1,1)), silent=TRUE); print(r)
s <- newSubscene3d("replace","replace","replace", newviewport=c(128,0,128,128))
cat("subvp:", par3d("viewport"), "\n")
par3d(windowRect=c(0,0,400,400)); cat("after resize subvp:", par3d("viewport", subscene=s), " root:", par3d("viewport", subscene=subsceneInfo("root")$id),"\n")
par3d(viewport = c(10, 20, 100, 50), subscene = s); cat("set subvp:", par3d("viewport", subscene=s), "\n")
useSubscene3d(s); points3d(1:3,1:3,1:3); cat("u2w sub:", rgl.user2window(2,2,2), "\n")
f <- tempfile(fileext=".png"); snapshot3d(f, width=150, height=100, webshot=FALSE); cat("snapdim:", dim(png::readPNG(f)), " wr after:", par3d("windowRect"), "\n")
close3d()
# userProjection (test "userProjection changes the projection as rgl's does").
open3d(); par3d(windowRect=c(0,0,256,256))
points3d(c(0,1,2), c(0,2,1), c(0,1,3))
up <- diag(4); up[1,1] <- 0.5; up[1,4] <- 0.25; up[2,4] <- -0.1
par3d(userProjection = up)
dput(list(up = par3d("userProjection"), proj = par3d("projMatrix"), u2w = rgl.user2window(c(0,1,2), c(0,2,1), c(0,1,3))))
