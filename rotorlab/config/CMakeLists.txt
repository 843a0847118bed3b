# module config
