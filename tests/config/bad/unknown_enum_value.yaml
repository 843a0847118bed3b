name: bad
plant: {model: exact}
