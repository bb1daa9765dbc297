# tools: filled in below.
