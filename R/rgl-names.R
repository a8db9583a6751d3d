#' The names of material and par3d properties
#'
#' rgl's lists of the properties [material3d()] and [par3d()] know:
#' `rgl.material.names` and `rgl.par3d.names` hold every name,
#' `rgl.material.readonly` and `rgl.par3d.readonly` those that can only be
#' read (`par3d(no.readonly = TRUE)` leaves the latter out). They are
#' rglvtk's own lists: `material3d()` also has `texmode` (how a texture
#' combines with the colour), which rgl 1.0.1 lacks; otherwise the names are
#' rgl's.
#'
#' @format Character vectors.
#' @examples
#' rgl.material.names
#' setdiff(rgl.par3d.names, rgl.par3d.readonly)  # what par3d() can set
#' @name rgl.material.names
#' @aliases rgl.material.readonly rgl.par3d.names rgl.par3d.readonly
NULL

#' @export
rgl.material.names <- names(material3d_defaults())

#' @export
rgl.material.readonly <- "isTransparent"

#' @export
rgl.par3d.names <- par3d_names

#' @export
rgl.par3d.readonly <- par3d_readonly
