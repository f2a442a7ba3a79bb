width: 12
width: 13
