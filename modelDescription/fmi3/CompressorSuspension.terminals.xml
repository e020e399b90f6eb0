<?xml version="1.0" encoding="UTF-8"?>
<fmiTerminalsAndIcons fmiVersion="3.0">
  <Terminals>
    <Terminal name="shellMount" matchingRule="plug" terminalKind="compressor-suspension.mount" description="The four springs&apos; seat on the shell: the shell&apos;s motion at B in, the springs&apos; load on the shell at B out">
      <TerminalMemberVariable variableName="base.Fx" memberName="Fx" variableKind="signal"/>
      <TerminalMemberVariable variableName="base.Fy" memberName="Fy" variableKind="signal"/>
      <TerminalMemberVariable variableName="base.Fz" memberName="Fz" variableKind="signal"/>
      <TerminalMemberVariable variableName="base.Mx" memberName="Mx" variableKind="signal"/>
      <TerminalMemberVariable variableName="base.My" memberName="My" variableKind="signal"/>
      <TerminalMemberVariable variableName="base.Mz" memberName="Mz" variableKind="signal"/>
      <TerminalMemberVariable variableName="shell.x" memberName="x" variableKind="signal"/>
      <TerminalMemberVariable variableName="shell.y" memberName="y" variableKind="signal"/>
      <TerminalMemberVariable variableName="shell.z" memberName="z" variableKind="signal"/>
      <TerminalMemberVariable variableName="shell.phi" memberName="phi" variableKind="signal"/>
      <TerminalMemberVariable variableName="shell.theta" memberName="theta" variableKind="signal"/>
      <TerminalMemberVariable variableName="shell.psi" memberName="psi" variableKind="signal"/>
      <TerminalMemberVariable variableName="shell.vx" memberName="vx" variableKind="signal"/>
      <TerminalMemberVariable variableName="shell.vy" memberName="vy" variableKind="signal"/>
      <TerminalMemberVariable variableName="shell.vz" memberName="vz" variableKind="signal"/>
      <TerminalMemberVariable variableName="shell.omegaX" memberName="omegaX" variableKind="signal"/>
      <TerminalMemberVariable variableName="shell.omegaY" memberName="omegaY" variableKind="signal"/>
      <TerminalMemberVariable variableName="shell.omegaZ" memberName="omegaZ" variableKind="signal"/>
    </Terminal>
    <Terminal name="shaft" matchingRule="plug" terminalKind="compressor-suspension.shaft" description="The crank shaft: the crank speed and its rate in (from the drive)">
      <TerminalMemberVariable variableName="crank.speed" memberName="speed" variableKind="signal"/>
      <TerminalMemberVariable variableName="crank.speedRate" memberName="speedRate" variableKind="signal"/>
    </Terminal>
  </Terminals>
</fmiTerminalsAndIcons>
