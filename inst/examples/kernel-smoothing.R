# Thesis section 6.2.2: kernel smoothing, as the thesis prints it.
# Usage: Rscript kernel-smoothing.R [output.png]
library(rglvtk)
library(sm)
out <- commandArgs(trailingOnly = TRUE)
out <- if (length(out)) out[1] else "kernel-smoothing.png"
set.seed(2003)
if (rgl.cur() == 0) rgl.open(width = 640, height = 480)

n<-100; ngrid<-100
x<-rnorm(n); z<-rnorm(n)
smobj<-sm.density(cbind(x,z), display="none", ngrid=ngrid)
sm.y <-smobj$estimate
xgrid <- seq(min(x),max(x),len=ngrid)
zgrid <- seq(min(z),max(z),len=ngrid)
bi.y <- dnorm(xgrid)%*%t(dnorm(zgrid))
yscale<-20
rgl.clear(); rgl.bg(color="#887777")
rgl.spheres(x,rep(0,n),z,radius=0.1,color="#CCCCFF")
rgl.surface(xgrid,zgrid,sm.y*yscale,color="#FF2222",alpha=0.5)
rgl.surface(xgrid,zgrid,bi.y*yscale,color="#CCCCFF",front="lines")

rgl.viewpoint(theta = 30, phi = 25, fov = 45)
rgl.snapshot(out)
