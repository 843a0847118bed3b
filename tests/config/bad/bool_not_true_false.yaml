name: bad
plant:
  motor_lag: yes
