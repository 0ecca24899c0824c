namespace hb {}
