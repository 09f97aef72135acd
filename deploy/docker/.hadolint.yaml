ignored:
  # Debian package versions change with every point release; the base image tag pins the
  # release, and ca-certificates is the only package installed.
  - DL3008
