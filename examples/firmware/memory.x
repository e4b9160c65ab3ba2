/* QEMU's mps2-an386 (`info mtree`): ZBT SSRAM1, 4 MiB at 0x00000000, holds the code and
   the vector table; ZBT SSRAM2/3, 4 MiB at 0x20000000, is RAM. The lengths below are an
   STM32F4-class part's instead (1 MiB flash, 128 KiB RAM), so a firmware that links here
   also fits such a chip. */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 1024K
  RAM   : ORIGIN = 0x20000000, LENGTH = 128K
}
