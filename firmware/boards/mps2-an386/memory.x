/* Arm MPS2+ AN386 (Cortex-M4F) as QEMU models it: 4 MiB SSRAM1 for code, SSRAM2/3 for data. */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   : ORIGIN = 0x20000000, LENGTH = 4M
}
