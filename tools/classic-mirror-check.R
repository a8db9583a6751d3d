# Runs the real classic rgl demos and help-page examples under rgl 1.0.1 and under
# rglvtk and compares the pictures. A developer tool, not part of the test suite: it
# reads rgl's own scripts from a clone of rgl's history at run time and writes them,
# their data and the pictures only into the work folder. Nothing of rgl is committed.
#
# Usage, from the top of the checkout (rglvtk installed in the library R_LIBS names):
#   Rscript tools/classic-mirror-check.R --mirror=/path/to/rgl.git [--work=DIR]
#       [--only=REGEX] [--list]
#
#   --mirror  a git directory (bare or not) of rgl's history, 0.64 (2003) onwards
#   --work    where scripts, data and pictures go (default: a new folder under tempdir)
#   --only    check only the sources whose label matches the regular expression
#   --list    only list the qualifying sources, run nothing
#
# Sources: demo/*.r and the \examples{} of man/*.Rd of each release from 0.64 to 0.92
# (the tags r0_64-* to r0_72 and, per minor version, the last commit of it in the history
# of DESCRIPTION), identical texts counted once under their first version. A source
# qualifies when every rgl function it names is one of the classic device functions
# below (names it defines itself do not count) and it loads no package but rgl and sm.
# Each one runs in its own process under rgl 1.0.1 (xvfb-run) and under rglvtk, on a
# 256 x 256 device that the harness opens (rgl.open() in the script opens another of the
# same size), with tests/testthat/helper-classic.R's harness, and the two snapshots are
# compared with tests/testthat/helper-compare.R (the random numbers are seeded alike on
# both sides with set.seed(1)). It prints one row per source and a
# summary line "N examples, N run under rgl, N run under rglvtk, N match".

args <- commandArgs(trailingOnly = TRUE)
arg_value <- function(name, default = NULL) {
  hit <- grep(sprintf("^--%s=", name), args, value = TRUE)
  if (length(hit) == 0) default else sub(sprintf("^--%s=", name), "", hit[length(hit)])
}
mirror <- arg_value("mirror")
if (is.null(mirror)) stop("usage: Rscript tools/classic-mirror-check.R --mirror=/path/to/rgl.git")
mirror <- normalizePath(mirror)
if (dir.exists(file.path(mirror, ".git"))) mirror <- file.path(mirror, ".git")
work <- arg_value("work", file.path(tempdir(), "classic-mirror-check"))
only <- arg_value("only")
list_only <- "--list" %in% args
dir.create(work, recursive = TRUE, showWarnings = FALSE)
work <- normalizePath(work)

helper_classic <- normalizePath(file.path("tests", "testthat", "helper-classic.R"))
helper_compare <- normalizePath(file.path("tests", "testthat", "helper-compare.R"))
source(helper_classic)
source(helper_compare)

classic_api <- c("rgl.open", "rgl.close", "rgl.clear", "rgl.pop", "rgl.ids", "rgl.set",
                 "rgl.cur", "rgl.points", "rgl.lines", "rgl.triangles", "rgl.quads",
                 "rgl.spheres", "rgl.texts", "rgl.surface", "rgl.sprites", "rgl.bg",
                 "rgl.bbox", "rgl.light", "rgl.viewpoint", "rgl.material", "rgl.snapshot",
                 "rgl.pixels", "rgl.bringtotop", "rgl.user2window", "rgl.window2user",
                 "rgl.projection", "rgl.postscript")
allowed_packages <- c("rgl", "sm")

# --- Reading the history -------------------------------------------------------------

git <- function(...) {
  out <- suppressWarnings(system2("git", c(paste0("--git-dir=", shQuote(mirror)), ...),
                                  stdout = TRUE, stderr = FALSE))
  if (!is.null(attr(out, "status")) && attr(out, "status") != 0) character() else out
}
# A file's lines at a commit, without carriage returns or a byte-order mark.
git_show <- function(commit, path) {
  lines <- git("show", shQuote(paste0(commit, ":", path)))
  sub("^\ufeff", "", sub("\r$", "", lines))
}

# Releases 0.64 ... 0.92: the old tags, then per minor version the newest commit that
# has it in DESCRIPTION.
release_commits <- function() {
  tags <- grep("^r0_(6[4-9]|7[0-2])", git("tag"), value = TRUE)
  tagged <- data.frame(commit = vapply(tags, function(t) git("rev-list", "-n", "1", t), ""),
                       version = sub("^r", "", gsub("_", ".", tags)), stringsAsFactors = FALSE)
  log <- git("log", "--all", "--format=%H", "--", "DESCRIPTION")
  versions <- vapply(log, function(c) {
    v <- grep("^Version:", git_show(c, "DESCRIPTION"), value = TRUE)
    if (length(v) == 0) NA_character_ else trimws(sub("^Version:", "", v[1]))
  }, "")
  minor <- sub("^(0\\.[0-9]+).*", "\\1", versions)
  keep <- !is.na(versions) & grepl("^0\\.(6[4-9]|[78][0-9]|9[0-2])$", minor) & !duplicated(minor)
  logged <- data.frame(commit = log[keep], version = versions[keep], stringsAsFactors = FALSE)
  out <- rbind(tagged, logged)
  out <- out[!duplicated(out$commit), ]
  out[order(numeric_version(gsub("-", ".", out$version), strict = FALSE)), ]
}

# The R code of one Rd file's \examples{}, or NULL.
rd_examples <- function(lines) {
  rd_file <- tempfile(fileext = ".Rd")
  writeLines(lines, rd_file)
  rd <- tryCatch(suppressWarnings(tools::parse_Rd(rd_file)), error = function(e) NULL)
  if (is.null(rd)) return(NULL)
  tags <- vapply(rd, function(x) attr(x, "Rd_tag"), "")
  if (!"\\examples" %in% tags) return(NULL)
  out <- tempfile(fileext = ".R")
  tryCatch(suppressWarnings(tools::Rd2ex(rd, out, commentDontrun = TRUE)),
           error = function(e) NULL)
  if (!file.exists(out)) return(NULL)
  code <- readLines(out, warn = FALSE)
  if (!any(nzchar(trimws(sub("#.*", "", code))))) NULL else code
}

# Names of the functions a release of rgl defines in R/ (and exports).
rgl_function_names <- function(commit) {
  files <- grep("^R/.*\\.[Rr]$", git("ls-tree", "-r", "--name-only", commit), value = TRUE)
  names <- character()
  for (f in files) {
    exprs <- tryCatch(parse(text = git_show(commit, f), keep.source = FALSE),
                      error = function(e) NULL)
    for (e in exprs) {
      if (is.call(e) && as.character(e[[1]]) %in% c("<-", "=") && is.name(e[[2]])) {
        names <- c(names, as.character(e[[2]]))
      }
    }
  }
  # export() lists of the release's NAMESPACE (from 0.67 on).
  exported <- character()
  ns <- tryCatch(parse(text = git_show(commit, "NAMESPACE"), keep.source = FALSE),
                 error = function(e) NULL)
  for (e in ns) {
    if (is.call(e) && identical(e[[1]], as.name("export"))) {
      exported <- c(exported, vapply(as.list(e)[-1], as.character, ""))
    }
  }
  unique(c(names, exported))
}

# Functions of base R and of the packages the scripts may use: never rgl's.
base_function_names <- function() {
  pkgs <- c("base", "stats", "graphics", "grDevices", "utils", "methods", "datasets",
            if (nzchar(system.file(package = "sm"))) "sm")
  unique(unlist(lapply(pkgs, function(p) getNamespaceExports(p))))
}

installed_rgl_exports <- function() {
  if (!nzchar(system.file(package = "rgl"))) return(character())
  parseNamespaceFile("rgl", dirname(system.file(package = "rgl")))$exports
}

# Why a script does not qualify, or character(0) when it does.
disqualify <- function(code, rgl_names) {
  exprs <- tryCatch(parse(text = code, keep.source = FALSE), error = function(e) e)
  if (inherits(exprs, "error")) return(paste("does not parse:", conditionMessage(exprs)))
  used <- unique(all.names(exprs))
  # Names the script binds itself (x <- function ..., formal arguments) are its own.
  own <- character()
  walk <- function(e) {
    if (is.call(e)) {
      head <- e[[1]]
      if (is.name(head) && as.character(head) %in% c("<-", "=", "<<-") && is.name(e[[2]])) {
        own <<- c(own, as.character(e[[2]]))
      }
      if (is.name(head) && as.character(head) == "function") own <<- c(own, names(e[[2]]))
      for (part in as.list(e)[-1]) if (!missing(part)) walk(part)
    }
  }
  for (e in exprs) walk(e)
  foreign <- setdiff(intersect(used, c(rgl_names, grep("^rgl\\.", used, value = TRUE))),
                     c(classic_api, own))
  reasons <- character()
  if (length(foreign)) reasons <- c(reasons, paste("uses", paste(sort(foreign), collapse = ", ")))
  # Packages loaded by library() / require() / requireNamespace().
  pkgs <- character()
  find_pkgs <- function(e) {
    if (is.call(e)) {
      if (is.name(e[[1]]) && as.character(e[[1]]) %in% c("library", "require",
                                                          "requireNamespace") &&
          length(e) > 1) {
        pkgs <<- c(pkgs, as.character(e[[2]]))
      }
      for (part in as.list(e)[-1]) if (!missing(part)) find_pkgs(part)
    }
  }
  for (e in exprs) find_pkgs(e)
  others <- setdiff(pkgs, allowed_packages)
  if (length(others)) reasons <- c(reasons, paste("loads", paste(others, collapse = ", ")))
  if (any(c("demo", "example") %in% used)) reasons <- c(reasons, "runs other examples")
  reasons
}

# --- Collecting the sources ------------------------------------------------------------

collect_sources <- function() {
  releases <- release_commits()
  rgl_exports <- installed_rgl_exports()
  base_names <- base_function_names()
  sources <- list()
  seen <- character()
  for (i in seq_len(nrow(releases))) {
    commit <- releases$commit[i]
    version <- releases$version[i]
    files <- git("ls-tree", "-r", "--name-only", commit)
    rgl_names <- setdiff(unique(c(rgl_function_names(commit), rgl_exports)), base_names)
    candidates <- c(grep("^demo/[^/]*\\.[rR]$", files, value = TRUE),
                    grep("^man/[^/]*\\.Rd$", files, value = TRUE))
    for (path in candidates) {
      text <- git_show(commit, path)
      code <- if (grepl("\\.Rd$", path)) rd_examples(text) else text
      if (is.null(code)) next
      key <- paste(code[!grepl("^### ", code)], collapse = "\n")
      if (key %in% seen) {
        j <- match(key, seen)
        sources[[j]]$versions <- c(sources[[j]]$versions, version)
        next
      }
      seen <- c(seen, key)
      label <- paste(version, path)
      if (label %in% vapply(sources, `[[`, "", "label")) {
        label <- sprintf("%s@%s %s", version, substr(commit, 1, 7), path)
      }
      sources[[length(sources) + 1]] <- list(
        label = label, version = version, commit = commit, path = path,
        code = code, versions = version, reasons = disqualify(code, rgl_names))
    }
  }
  sources
}

# The installed-package tree of a release (inst/ and demo/ data) for its system.file().
extract_tree <- function(commit, version) {
  tree <- file.path(work, "trees", version)
  if (dir.exists(tree)) return(tree)
  files <- git("ls-tree", "-r", "--name-only", commit)
  wanted <- c(grep("^inst/", files, value = TRUE),
              grep("^demo/", files, value = TRUE))
  wanted <- wanted[!grepl("\\.(r|R|Rd)$", wanted) | grepl("^inst/", wanted)]
  for (f in wanted) {
    target <- file.path(tree, sub("^inst/", "", f))
    dir.create(dirname(target), recursive = TRUE, showWarnings = FALSE)
    blob <- system2("git", c(paste0("--git-dir=", shQuote(mirror)), "show",
                             shQuote(paste0(commit, ":", f))), stdout = target, stderr = FALSE)
  }
  tree
}

# --- Running ---------------------------------------------------------------------------

# The R code of one run. `side` is "rgl" or "rglvtk".
driver_code <- function(side, script, tree, png_file, status_file) {
  common <- c(
    sprintf("source(%s)", deparse(helper_classic)),
    sprintf("tree <- %s", deparse(tree)),
    # The release's own data and textures first, then the installed rgl's; neither
    # lookup loads rgl.
    "bindings <- list(",
    "  system.file = function(..., package = 'base', lib.loc = NULL, mustWork = FALSE) {",
    "    if (identical(package, 'rgl')) {",
    "      f <- file.path(tree, ...)",
    "      if (length(f) == 1 && file.exists(f)) return(f)",
    "    }",
    "    base::system.file(..., package = package, lib.loc = lib.loc, mustWork = mustWork)",
    "  },",
    "  library = function(package, ..., character.only = FALSE) {",
    "    p <- if (character.only) package else as.character(substitute(package))",
    "    if (p == 'rgl') invisible(TRUE) else base::library(p, character.only = TRUE, ...)",
    "  },",
    "  require = function(package, ..., character.only = FALSE) {",
    "    p <- if (character.only) package else as.character(substitute(package))",
    "    if (p == 'rgl') invisible(TRUE) else",
    "      suppressWarnings(base::require(p, character.only = TRUE, ...))",
    "  },",
    "  rgl.open = open_256)",
    "status <- 'ok'")
  run <- c(
    # Classic examples draw rnorm() without a seed; both sides get the same numbers.
    "set.seed(1)",
    "status <- tryCatch({",
    sprintf("  run_classic_script(%s, NULL, bindings = bindings)", deparse(script)),
    "  'ok'",
    "}, error = function(e) paste('error:', conditionMessage(e)))",
    sprintf("if (rgl.cur() > 0) try(rgl.snapshot(%s))", deparse(png_file)))
  if (side == "rgl") {
    c("options(rgl.useNULL = FALSE, warn = -1)",
      "suppressPackageStartupMessages(library(rgl))",
      "open_256 <- function(...) {",
      "  rgl::rgl.open(...)",
      "  par3d(windowRect = c(0, 0, 256, 256))",
      "  for (i in 1:50) if (all(par3d('viewport')[3:4] == 256)) break else Sys.sleep(0.1)",
      # SPEC 3: rglvtk's new devices are black where RGL's were grey (0.3); the
      # comparison starts both from black, as tools/classic-references.R does.
      "  rgl.bg(color = 'black')",
      "}",
      common,
      "suppressWarnings({",
      "open_256()",
      run,
      "})",
      sprintf("writeLines(status, %s)", deparse(status_file)))
  } else {
    c("suppressPackageStartupMessages(library(rglvtk))",
      "options(rglvtk.display = 'private')",
      "open_256 <- function(...) rgl.open(width = 256, height = 256, offscreen = TRUE)",
      common,
      "open_256()",
      run,
      "if ('rgl' %in% loadedNamespaces()) status <- paste(status, '(rgl was loaded!)')",
      sprintf("writeLines(status, %s)", deparse(status_file)))
  }
}

run_side <- function(side, script, tree, stem) {
  png_file <- paste0(stem, "-", side, ".png")
  status_file <- paste0(stem, "-", side, ".status")
  driver <- paste0(stem, "-", side, "-driver.R")
  unlink(c(png_file, status_file))
  writeLines(driver_code(side, script, tree, png_file, status_file), driver)
  rscript <- file.path(R.home("bin"), "Rscript")
  command <- if (side == "rgl") {
    c("xvfb-run", "-a", "-s", shQuote("-screen 0 1024x768x24"), rscript)
  } else {
    rscript
  }
  log <- paste0(stem, "-", side, ".log")
  suppressWarnings(system2(command[1], c(command[-1], "--vanilla", shQuote(driver)),
                           stdout = log, stderr = log, timeout = 180))
  status <- if (file.exists(status_file)) readLines(status_file)[1] else {
    tail_lines <- utils::tail(readLines(log, warn = FALSE), 3)
    paste("crashed or timed out:", paste(tail_lines, collapse = " | "))
  }
  list(status = status, png = if (file.exists(png_file)) png_file else NA_character_)
}

sources <- collect_sources()
if (!is.null(only)) sources <- Filter(function(s) grepl(only, s$label), sources)
qualifying <- Filter(function(s) length(s$reasons) == 0, sources)
cat(sprintf("%d distinct demos and examples in %s releases 0.64-0.92; %d qualify\n\n",
            length(sources), mirror, length(qualifying)))
if (list_only) {
  for (s in sources) {
    cat(sprintf("%-40s %s\n", s$label,
                if (length(s$reasons)) paste(s$reasons, collapse = "; ") else "QUALIFIES"))
  }
  quit(status = 0)
}

dir.create(file.path(work, "runs"), showWarnings = FALSE)
rows <- list()
for (s in qualifying) {
  stem <- file.path(work, "runs", gsub("[^A-Za-z0-9.-]+", "_", s$label))
  script <- paste0(stem, ".R")
  writeLines(s$code, script)
  tree <- extract_tree(s$commit, s$version)
  on_rgl <- run_side("rgl", script, tree, stem)
  on_vtk <- run_side("rglvtk", script, tree, stem)
  cmp <- if (!is.na(on_rgl$png) && !is.na(on_vtk$png)) {
    compare_with_reference(on_vtk$png, on_rgl$png)
  } else {
    list(mask_iou = NA, colour_match = NA, block_mad = NA, block_outliers = NA,
         verdict = "no pair")
  }
  if (!is.na(on_rgl$png) && !is.na(on_vtk$png) && cmp$verdict != "match") {
    write_diff_png(on_vtk$png, on_rgl$png, paste0(stem, "-diff.png"))
  }
  rows[[length(rows) + 1]] <- data.frame(
    source = s$label, versions = length(s$versions),
    rgl = on_rgl$status, rglvtk = on_vtk$status,
    iou = cmp$mask_iou, colour = cmp$colour_match, mad = cmp$block_mad,
    outliers = cmp$block_outliers, verdict = cmp$verdict, stringsAsFactors = FALSE)
  r <- rows[[length(rows)]]
  cat(sprintf("%-38s %-4s %-6s IoU %5.3f colour %5.3f MAD %5.1f out %5.3f  %-7s %s\n",
              r$source, if (r$rgl == "ok") "ok" else "FAIL",
              if (r$rglvtk == "ok") "ok" else "FAIL", r$iou, r$colour, r$mad, r$outliers,
              r$verdict,
              paste(c(if (r$rgl != "ok") paste("rgl:", r$rgl),
                      if (r$rglvtk != "ok") paste("rglvtk:", r$rglvtk)), collapse = "  ")))
}
table <- do.call(rbind, rows)
utils::write.csv(table, file.path(work, "results.csv"), row.names = FALSE)
cat(sprintf("\npictures and scripts in %s; table in %s\n", file.path(work, "runs"),
            file.path(work, "results.csv")))
cat(sprintf("%d examples, %d run under rgl, %d run under rglvtk, %d match\n", nrow(table),
            sum(table$rgl == "ok"), sum(table$rglvtk == "ok"), sum(table$verdict == "match")))
