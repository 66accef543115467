/* QEMU mps2-an386 (Cortex-M4F) and mps2-an500 (Cortex-M7): 4 MiB SSRAM1 at 0 holds code (the
 * image budget is checked separately), 4 MiB SSRAM2/3 at 0x20000000 holds data and stack.
 * The stack is a fixed 16 KiB region at the top of RAM, painted at reset to measure its use. */
MEMORY {
  FLASH (rwx) : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
STACK_SIZE = 16K;
ENTRY(Reset_Handler)
SECTIONS {
  .text : {
    KEEP(*(.vectors))
    *(.text*)
    *(.rodata*)
    . = ALIGN(4);
  } > FLASH
  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH
  .data : { . = ALIGN(4); __data_start = .; *(.data*) . = ALIGN(4); __data_end = .; } > RAM AT> FLASH
  __data_load = LOADADDR(.data);
  .bss (NOLOAD) : { . = ALIGN(4); __bss_start__ = .; *(.bss*) *(COMMON) . = ALIGN(8); __bss_end__ = .; } > RAM
  __stack_top = ORIGIN(RAM) + LENGTH(RAM);
  __stack_limit = __stack_top - STACK_SIZE;
  ASSERT(__bss_end__ <= __stack_limit, "RAM overflow into the stack region")
}
