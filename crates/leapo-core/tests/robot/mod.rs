mod bicycle;
mod shape;
