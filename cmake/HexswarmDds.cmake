# DDS vendor options. Each defaults to ON; forcing one ON without the vendor's
# packages stops with a clear error. (Filled in by the DDS adapters.)
