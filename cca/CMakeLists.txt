# cca: filled in below.
