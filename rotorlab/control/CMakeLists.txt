# module control
