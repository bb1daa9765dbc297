# src: filled in below.
