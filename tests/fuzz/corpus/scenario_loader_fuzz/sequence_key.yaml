[width]: 3
