# vk: filled in below.
