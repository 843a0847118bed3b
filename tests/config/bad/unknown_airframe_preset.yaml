name: bad
airframe: heavy
