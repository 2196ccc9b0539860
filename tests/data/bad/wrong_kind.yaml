name: bad
system: 5
tether: {}
