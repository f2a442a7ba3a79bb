width: -5
radius: .nan
