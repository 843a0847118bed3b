# module sim
