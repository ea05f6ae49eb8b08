/* LEON3 on QEMU leon3_generic: RAM at 0x40000000; QEMU loads the ELF. */
ENTRY(_start)
MEMORY { RAM (rwx) : ORIGIN = 0x40000000, LENGTH = 8M }
SECTIONS {
  .text : { KEEP(*(.text.trap_table)) *(.text .text.*) } > RAM
  .rodata : ALIGN(8) { *(.rodata .rodata.*) } > RAM
  .data : ALIGN(8) { *(.data .data.*) } > RAM
  .bss (NOLOAD) : ALIGN(8) { __bss_start = .; *(.bss .bss.* COMMON) . = ALIGN(8); __bss_end = .; } > RAM
  _stack_top = ORIGIN(RAM) + LENGTH(RAM);
  /DISCARD/ : { *(.eh_frame*) *(.comment) }
}
